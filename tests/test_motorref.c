/* Reference motors: every file of ../shared/reference/motors parses; every motor digest stored in
 * the or24-* reference designs is found in thrustcurve-2015/; RockSim's own figures (Itot,
 * burn-time) agree with ours; class letters agree with designations. Skips when the reference
 * folder is absent. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "og_test.h"
#include "ogive/io.h"
#include "ogive/motordb.h"
#include "ogive/motorfile.h"

static char dir_2010[512], dir_2015[512];
static og_motordb *db_2015;

static int setup(void **state)
{
    const char *shared = og_test_shared_dir();
    (void)state;
    if (!shared)
        return 0;
    snprintf(dir_2010, sizeof dir_2010, "%s/reference/motors/thrustcurve-2010", shared);
    snprintf(dir_2015, sizeof dir_2015, "%s/reference/motors/thrustcurve-2015", shared);
    db_2015 = og_motordb_new();
    if (!db_2015 || og_motordb_add_dir(db_2015, dir_2015, NULL, NULL) != OG_OK)
        return -1;
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    og_motordb_free(db_2015);
    return 0;
}

#define NEED_REFERENCE()                                                              \
    do {                                                                              \
        if (!db_2015) {                                                               \
            print_message("../shared/reference is absent: reference motor test skipped\n"); \
            skip();                                                                   \
        }                                                                             \
    } while (0)

/* GIVEN both thrustcurve.org folders WHEN loaded THEN every .eng and .rse file parses */
static void test_every_file_parses(void **state)
{
    const char *dirs[2];
    int d;
    (void)state;
    NEED_REFERENCE();
    dirs[0] = dir_2010;
    dirs[1] = dir_2015;
    for (d = 0; d < 2; d++) {
        og_motordb *db = og_motordb_new();
        og_error err;
        int files = 0;
        size_t i;
        assert_int_equal(og_motordb_add_dir(db, dirs[d], &files, &err), OG_OK);
        for (i = 0; i < og_motordb_error_count(db); i++)
            print_error("%s: %s\n", og_motordb_error(db, i)->where, og_motordb_error(db, i)->message);
        assert_int_equal(og_motordb_error_count(db), 0);
        print_message("%s: %d files, %zu motors, all parsed\n", dirs[d], files, og_motordb_count(db));
        assert_true(files > 800);
        assert_true(og_motordb_count(db) >= (size_t)files);
        og_motordb_free(db);
    }
}

/* The motors of the or24-* designs, as stored in their rocket.ork (extracted with
 * `unzip -p designs/or24-*.ork rocket.ork | grep -A8 '<motor '`): manufacturer, designation, digest.
 * Expected data taken from the reference designs. */
static const char *const design_motors[][3] = {
    {"Estes", "A8", "22aec01287ea1e3b8c6f66b26fe5fea6"},     {"Estes", "B4", "c15b9b96bf06e0ab896394787da3c47e"},
    {"Estes", "B6", "524787762ca4da7db6dbfb7e43b4cd09"},     {"Estes", "C6", "c8743ef3fa99e14a89885cbe0ead47b2"},
    {"Estes", "D12", "ec683e131a2b32950561abfe011b0afc"},    {"AeroTech", "G40W", "96f84e3d549cb6ae6e52df6732fe1bfc"},
    {"AeroTech", "G80T", "bc77ef06b0e4f9471985fe24e1d7fbd6"}, {"AeroTech", "G64W", "d72e5f01400ce95e40c3f4f4990a67f8"},
    {"AeroTech", "H148R", "18271c30f81ec3213a037e53a5b678dc"}, {"AeroTech", "H242T", "e49249080ef9c1671ec2a86418848af9"},
    {"AeroTech", "H669N", "dfeac53db6e18bc3583856fb9f06272e"}, {"AeroTech", "H999N", "e8c8cdd09c63c4fc3d6790252de6049a"},
    {"AeroTech", "I59WN", "98ae79d6746a616fdd637d75f4c97eb6"}, {"AeroTech", "I211W", "6f055ac96725164ac5814d96f109b8d5"},
    {"AeroTech", "I357T", "c18a3e543f11f1c7369459f239a3477e"}, {"AeroTech", "I1299N", "6b4aebccc355196a4e289ce84d517b0e"},
    {"AeroTech", "J570W", "14373c65485521035497b1db20e110d3"}, {"AeroTech", "K550W", "822e1d4ed7924f9dea7a62b5f5ff2823"},
};

/* GIVEN the digests OpenRocket 24.12 stored in the or24 designs WHEN looked up in thrustcurve-2015
 * THEN each is found, from the same manufacturer, and of the class its designation says */
static void test_design_digests(void **state)
{
    size_t i, n = sizeof design_motors / sizeof design_motors[0];
    (void)state;
    NEED_REFERENCE();
    for (i = 0; i < n; i++) {
        size_t k = og_motordb_find_digest(db_2015, design_motors[i][2]);
        const og_motor *m;
        char letter[2] = {design_motors[i][1][0], '\0'};
        if (k == OG_MOTORDB_NONE)
            fail_msg("%s %s: digest %s not in thrustcurve-2015", design_motors[i][0], design_motors[i][1],
                     design_motors[i][2]);
        m = og_motordb_get(db_2015, k);
        assert_string_equal(og_motorfile_manufacturer(m->manufacturer, NULL), design_motors[i][0]);
        assert_string_equal(og_motor_class(m), letter);
        print_message("%-8s %-6s %s  %s %s (%s)\n", design_motors[i][0], design_motors[i][1], design_motors[i][2],
                      m->manufacturer, m->designation, strrchr(og_motordb_source(db_2015, k), '/') + 1);
    }
    print_message("%zu of %zu design digests found\n", n, n);
}

/* Reads a numeric attribute of the file's text ( name="value" ). Returns 1 on success. */
static int text_attribute(const char *text, const char *name, double *value)
{
    char key[64];
    const char *p = text;
    snprintf(key, sizeof key, "%s=\"", name);
    while ((p = strstr(p, key)) != NULL) {
        if (p > text && (p[-1] == ' ' || p[-1] == '\n' || p[-1] == '\r' || p[-1] == '\t')) {
            *value = strtod(p + strlen(key), NULL);
            return 1;
        }
        p++;
    }
    return 0;
}

/* Total impulse against the file's Itot: the worst observed is 0.129 % (double and float builds), plus
 * a margin of 0.12 % for another compiler's rounding of the trapezoid sum; a 0.3 % error fails. */
#define IMPULSE_TOL 0.0025

/* GIVEN every .rse of thrustcurve-2015 (one engine each) WHEN our figures are compared with the file's
 * Itot and burn-time attributes THEN total impulse agrees to IMPULSE_TOL, and burn time (ours: the time
 * of the last point) to 1 % or to the 0.005 s of burn-time's two printed decimals */
static void test_rse_figures(void **state)
{
    size_t i, files = 0, impulse_1pct = 0, burn_1pct = 0;
    double worst_impulse = 0, worst_burn = 0;
    const char *worst_burn_file = "";
    (void)state;
    NEED_REFERENCE();
    for (i = 0; i < og_motordb_count(db_2015); i++) {
        const char *source = og_motordb_source(db_2015, i);
        const og_motor *m = og_motordb_get(db_2015, i);
        size_t len = strlen(source);
        char *text = NULL;
        size_t size;
        double itot, burn, di, db;
        if (len < 4 || strcmp(source + len - 4, ".rse") != 0)
            continue;
        assert_int_equal(og_file_read(source, 0, &text, &size, NULL), OG_OK);
        assert_true(text_attribute(text, "Itot", &itot));
        assert_true(text_attribute(text, "burn-time", &burn));
        free(text);
        files++;
        di = fabs((double)og_motor_total_impulse(m) - itot) / itot;
        db = fabs((double)og_motor_burn_time(m) - burn);
        impulse_1pct += di <= 0.01;
        burn_1pct += db <= 0.01 * burn;
        if (di > worst_impulse)
            worst_impulse = di;
        if (db / burn > worst_burn) {
            worst_burn = db / burn;
            worst_burn_file = strrchr(source, '/') + 1;
        }
        if (di > IMPULSE_TOL)
            fail_msg("%s: total impulse %g N s, Itot %g", source, (double)og_motor_total_impulse(m), itot);
        if (db > 0.01 * burn && db > 0.005 + 1e-6)
            fail_msg("%s: burn time %g s, burn-time %g", source, (double)og_motor_burn_time(m), burn);
    }
    print_message("%zu .rse files: impulse within 1 %% in %zu (worst %.3f %%, tolerance 0.25 %%), burn time within 1 %% in %zu "
                  "(worst %.2f %%, %s, within burn-time's rounding)\n",
                  files, impulse_1pct, 100 * worst_impulse, burn_1pct, 100 * worst_burn, worst_burn_file);
    assert_true(files > 700);
}

/* The class letter a designation starts with ("C6" C, "1/2A6" 1/2A, "H128W" H), or NULL. */
static const char *designation_class(const og_motor *m, char *buf, size_t size)
{
    const char *d = m->designation;
    if (d[0] == '1' && d[1] == '/' && (d[2] == '2' || d[2] == '4' || d[2] == '8') && d[3] >= 'A' && d[3] <= 'Z') {
        snprintf(buf, size, "%.4s", d);
        return buf;
    }
    if (d[0] >= 'A' && d[0] <= 'Z' && d[1] >= '0' && d[1] <= '9') {
        snprintf(buf, size, "%c", d[0]);
        return buf;
    }
    return NULL;
}

/* GIVEN the or24 design motors and every thrustcurve-2015 motor named by its class (letter and
 * average thrust) WHEN classed by their total impulse THEN the design motors all agree, and at least
 * 95 % of the others (a measured curve can fall just outside its nominal class) */
static void test_class_letters(void **state)
{
    size_t i, named = 0, agree = 0;
    char buf[8];
    (void)state;
    NEED_REFERENCE();
    for (i = 0; i < og_motordb_count(db_2015); i++) {
        const og_motor *m = og_motordb_get(db_2015, i);
        const char *c = designation_class(m, buf, sizeof buf);
        if (!c)
            continue;
        named++;
        /* Table 2.1 has no 1/8A: those fall in 1/4A (0 - 0.625 N s) */
        agree += strcmp(c, og_motor_class(m)) == 0 || (strcmp(c, "1/8A") == 0 && !strcmp(og_motor_class(m), "1/4A"));
    }
    for (i = 0; i < sizeof design_motors / sizeof design_motors[0]; i++) {
        size_t k = og_motordb_find_digest(db_2015, design_motors[i][2]);
        char letter[2] = {design_motors[i][1][0], '\0'};
        assert_true(k != OG_MOTORDB_NONE);
        assert_string_equal(og_motor_class(og_motordb_get(db_2015, k)), letter);
    }
    print_message("class letter agrees with the designation for %zu of %zu thrustcurve-2015 motors (%.1f %%)\n", agree,
                  named, 100.0 * (double)agree / (double)named);
    assert_true(agree >= named * 95 / 100);
}

int main(void)
{
    int failed;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_file_parses),
        cmocka_unit_test(test_design_digests),
        cmocka_unit_test(test_rse_figures),
        cmocka_unit_test(test_class_letters),
    };
    /* the cases that need no reference data run; with it absent the whole reports skipped */
    failed = cmocka_run_group_tests(tests, setup, teardown);
    return failed || og_test_shared_dir() ? failed : og_test_skip_reference("test_motorref");
}
