/* The bare-metal test program built for the host (tools/run-mcu.sh compiles it with the same `real`
 * and limits as an image): prints the image's result line, so that the two compare to the last bit. */
#include <stdio.h>
#include "flight.h"

int main(void)
{
    char line[160];
    int status = og_mcu_prepare();
    if (status == 0)
        status = og_mcu_fly();
    og_mcu_format(line, sizeof line, status);
    printf("%s\n", line);
    return status;
}
