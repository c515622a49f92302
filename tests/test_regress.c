/* Every input a fuzz target found that failed, replayed through the target's own body (tests/fuzz/):
 * tests/regress/ork/ through the .ork reader and writer, tests/regress/rkt/ through the RockSim reader
 * and the convert round trip, tests/regress/motorfile/ through the motor
 * file parsers, tests/regress/motordb/ through the motor database, tests/regress/design/ through the design program (a file named strict-* with the
 * strict check too). The target's checks become cmocka failures; a crash is one of course, and the
 * sanitizer build and the valgrind setup see leaks and bad reads. The files are kept as libFuzzer
 * wrote them, renamed after what they found. */
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <libxml/parser.h>
#include "og_test.h"
#include "ogive/io.h"
#include "fuzz/fuzz.h"

static const char *current;

static void fail_hook(const char *message)
{
    fail_msg("%s: %s", current, message);
}

typedef void (*replay_fn)(const char *name, const uint8_t *data, size_t size);

static int replay_dir(const char *target, replay_fn fn)
{
    char dir[512];
    DIR *d;
    struct dirent *e;
    int n = 0;
    snprintf(dir, sizeof dir, "%s/tests/regress/%s", OG_SOURCE_DIR, target);
    d = opendir(dir);
    if (!d)
        return 0; /* nothing found for this target yet */
    while ((e = readdir(d)) != NULL) {
        char path[1024];
        char *data;
        size_t size;
        og_error err;
        if (e->d_name[0] == '.' || !strcmp(e->d_name, "README"))
            continue;
        snprintf(path, sizeof path, "%s/%s", dir, e->d_name);
        if (og_file_read(path, 0, &data, &size, &err) != OG_OK)
            fail_msg("%s", err.message);
        current = path;
        fn(e->d_name, (const uint8_t *)data, size);
        free(data);
        n++;
    }
    closedir(d);
    print_message("%s: %d inputs replayed\n", target, n);
    return n;
}

static void ork(const char *name, const uint8_t *data, size_t size)
{
    (void)name;
    og_fuzz_ork(data, size);
}

static void rkt(const char *name, const uint8_t *data, size_t size)
{
    (void)name;
    og_fuzz_rkt(data, size);
}

static void motorfile(const char *name, const uint8_t *data, size_t size)
{
    (void)name;
    og_fuzz_motorfile(data, size);
}

static void motordb(const char *name, const uint8_t *data, size_t size)
{
    (void)name;
    og_fuzz_motordb(data, size);
}

static void design(const char *name, const uint8_t *data, size_t size)
{
    og_fuzz_design(data, size, !strncmp(name, "strict-", 7));
}

/* GIVEN each input the .ork target found THEN it loads or is refused with a message, and what loads
 * survives a round trip */
static void test_regress_ork(void **state)
{
    (void)state;
    assert_true(replay_dir("ork", ork) > 0);
}

/* GIVEN each input the RockSim target found THEN it loads or is refused with a message, and what loads
 * converts to an .ork that reads back the same */
static void test_regress_rkt(void **state)
{
    (void)state;
    (void)replay_dir("rkt", rkt);
}

/* GIVEN each input the motor file target found THEN every motor read is sane, every refusal explained */
static void test_regress_motorfile(void **state)
{
    (void)state;
    (void)replay_dir("motorfile", motorfile);
}

/* GIVEN each motor database the database target found THEN it is refused with a message naming the
 * file, or every record is a motor that the lookups take */
static void test_regress_motordb(void **state)
{
    (void)state;
    assert_true(replay_dir("motordb", motordb) > 0);
}

/* GIVEN each design program the design target found THEN validation refuses it with a message, or it
 * compiles and flies a bounded number of steps with no NaN in the summary */
static void test_regress_design(void **state)
{
    (void)state;
    assert_true(replay_dir("design", design) > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_regress_ork),
        cmocka_unit_test(test_regress_rkt),
        cmocka_unit_test(test_regress_motorfile),
        cmocka_unit_test(test_regress_motordb),
        cmocka_unit_test(test_regress_design),
    };
    xmlInitParser();
    og_fuzz_set_hook(fail_hook);
    return cmocka_run_group_tests(tests, NULL, NULL);
}
