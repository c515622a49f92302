#include <math.h>
#include <stdio.h>
#include <sys/stat.h>
#include "og_test.h"

void og_assert_near(double actual, double expected, double rel_tol, double abs_tol, const char *what,
                    const char *file, int line)
{
    double tol = abs_tol + rel_tol * fabs(expected);
    if (!(fabs(actual - expected) <= tol)) {
        print_error("%s = %.17g, expected %.17g (difference %.3g, tolerance %.3g)\n", what, actual, expected,
                    actual - expected, tol);
        _fail(file, line);
    }
}

const char *og_test_shared_dir(void)
{
    struct stat st;
    if (stat(OG_SHARED_DIR "/reference", &st) == 0 && S_ISDIR(st.st_mode))
        return OG_SHARED_DIR;
    return NULL;
}
