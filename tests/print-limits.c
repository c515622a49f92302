/* Prints the compile-time limits this build has, one "NAME VALUE" a line, for
 * tools/corpus-limits.py --check (the test corpus-limits). */
#include <stdio.h>
#include "ogive/config.h"

#define SHOW(name) printf("%s %ld\n", #name, (long)(name))

int main(void)
{
    SHOW(OG_MAX_COMPONENTS);
    SHOW(OG_MAX_FIN_POINTS);
    SHOW(OG_MAX_FIN_POINTS_TOTAL);
    SHOW(OG_MAX_TEXT);
    SHOW(OG_MAX_STAGES);
    SHOW(OG_MAX_NAME);
    SHOW(OG_MAX_CONFIGS);
    SHOW(OG_MAX_MOUNTS);
    SHOW(OG_MAX_CURVE_POINTS);
    SHOW(OG_MAX_WIND_LEVELS);
    SHOW(OG_MAX_CONFIG_EVENTS);
    SHOW(OG_MAX_MOTOR_DELAYS);
    SHOW(OG_MAX_RECOVERY);
    SHOW(OG_MAX_AERO_BODIES);
    SHOW(OG_MAX_AERO_FINS);
    SHOW(OG_MAX_AERO_PROTRUSIONS);
    SHOW(OG_MAX_AERO_TABLES);
    return 0;
}
