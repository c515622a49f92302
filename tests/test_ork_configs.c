/* Motor configurations edited in a file are saved by identity (their configid), not by place: each
 * configuration of a design deleted, each renamed, and one deleted while another is added in the same
 * save (so that the count stays the same), saved as plain XML and read back. The configurations left
 * keep their ids, names and motors; the deleted one's id is nowhere in the file (its
 * <motorconfiguration>, motors, ignition, deployment and separation settings gone); the simulations
 * keep naming the configuration they named (one that named the deleted configuration keeps its id in its
 * <conditions>: ogive-tui refuses that deletion). designs/simple.ork always; the reference designs when
 * ../shared/reference is present. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "og_test.h"
#include "ogive/ogive.h"
#include "ogive/ork.h"

static char tmpdir[256];
static char out_path[300];

static int setup(void **state)
{
    (void)state;
    if (og_test_tmpdir(tmpdir, sizeof tmpdir, "configs") != 0)
        return -1;
    snprintf(out_path, sizeof out_path, "%s/configs.ork", tmpdir);
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    return og_test_tmpdir_remove(tmpdir);
}

/* What a configuration is, read from its design. */
typedef struct config_view {
    char id[64];
    char name[128];
    char motors[512]; /* "mount name: manufacturer designation delay; ..." */
} config_view;

typedef struct design_view {
    int count;
    char default_id[64];
    config_view c[OG_MAX_CONFIGS];
    int sims;
    char sim_config[64][64]; /* each simulation's configid */
} design_view;

static void view_of(og_ork *o, design_view *v)
{
    const og_rocket *r = og_ork_rocket(o);
    int i, s;
    memset(v, 0, sizeof *v);
    v->count = r->config_count;
    if (r->default_config >= 0)
        snprintf(v->default_id, sizeof v->default_id, "%s", og_rocket_text(r, r->configs[r->default_config].id));
    for (i = 0; i < r->config_count; i++) {
        const og_config *c = &r->configs[i];
        size_t used = 0;
        snprintf(v->c[i].id, sizeof v->c[i].id, "%s", og_rocket_text(r, c->id));
        snprintf(v->c[i].name, sizeof v->c[i].name, "%s", og_rocket_text(r, c->name));
        for (s = 0; s < c->slot_count && used < sizeof v->c[i].motors; s++) {
            const og_motor_slot *m = &c->slots[s];
            if (m->mount == OG_NONE || m->designation == OG_TEXT_EMPTY)
                continue;
            used += (size_t)snprintf(v->c[i].motors + used, sizeof v->c[i].motors - used, "%s: %s %s %g; ",
                                     og_rocket_text(r, r->components[m->mount].name),
                                     og_rocket_text(r, m->manufacturer), og_rocket_text(r, m->designation),
                                     (double)m->delay);
        }
    }
    v->sims = og_ork_sim_count(o) < 64 ? og_ork_sim_count(o) : 64;
    for (s = 0; s < v->sims; s++) {
        const og_ork_sim *sim = og_ork_sim_get(o, s);
        snprintf(v->sim_config[s], sizeof v->sim_config[s], "%s",
                 sim->config >= 0 ? og_rocket_text(r, r->configs[sim->config].id) : sim->config_id);
    }
}

static og_ork *load(const char *path)
{
    og_ork *o;
    og_error err;
    if (og_ork_load(path, &o, &err) != OG_OK)
        fail_msg("%s: %s", path, err.message);
    return o;
}

/* The simulations' indexes follow their configurations' ids (as ogive-tui keeps them). */
static void reindex_sims(og_ork *o, const design_view *before)
{
    const og_rocket *r = og_ork_rocket(o);
    int s, i;
    for (s = 0; s < before->sims; s++) {
        og_ork_sim *sim = og_ork_sim_get(o, s);
        sim->config = -1;
        for (i = 0; i < r->config_count; i++)
            if (!strcmp(og_rocket_text(r, r->configs[i].id), before->sim_config[s]))
                sim->config = i;
    }
}

static char *slurp(const char *path)
{
    FILE *f = fopen(path, "rb");
    long n;
    char *buf;
    if (!f)
        fail_msg("cannot read %s", path);
    fseek(f, 0, SEEK_END);
    n = ftell(f);
    fseek(f, 0, SEEK_SET);
    buf = malloc((size_t)n + 1);
    if (!buf || fread(buf, 1, (size_t)n, f) != (size_t)n)
        fail_msg("cannot read %s", path);
    buf[n] = 0;
    fclose(f);
    return buf;
}

/* Saves o as plain XML, reads it back and compares with `want`; `gone` (may be NULL) must not be in
 * the file. */
static void save_and_check(og_ork *o, const design_view *want, const char *gone, const char *design,
                           const char *edit)
{
    og_error err;
    og_ork *back;
    design_view got;
    int i, s;
    if (og_ork_save_with(o, out_path, OG_CONTAINER_PLAIN, OG_SAVE_DROP_ENTRIES, &err) != OG_OK)
        fail_msg("%s, %s: save: %s", design, edit, err.message);
    back = load(out_path);
    view_of(back, &got);
    if (got.count != want->count)
        fail_msg("%s, %s: %d configurations read back, %d wanted", design, edit, got.count, want->count);
    if (strcmp(got.default_id, want->default_id))
        fail_msg("%s, %s: the default is '%s' read back, '%s' wanted", design, edit, got.default_id,
                 want->default_id);
    for (i = 0; i < got.count; i++)
        if (strcmp(got.c[i].id, want->c[i].id) || strcmp(got.c[i].name, want->c[i].name) ||
            strcmp(got.c[i].motors, want->c[i].motors))
            fail_msg("%s, %s: configuration %d read back is %s '%s' [%s], wanted %s '%s' [%s]", design, edit, i + 1,
                     got.c[i].id, got.c[i].name, got.c[i].motors, want->c[i].id, want->c[i].name, want->c[i].motors);
    for (s = 0; s < got.sims; s++)
        if (strcmp(got.sim_config[s], want->sim_config[s]))
            fail_msg("%s, %s: simulation %d names configuration %s read back, %s wanted", design, edit, s + 1,
                     got.sim_config[s], want->sim_config[s]);
    if (gone && gone[0]) {
        char attr[96], *text = slurp(out_path), *at;
        snprintf(attr, sizeof attr, "configid=\"%s\"", gone);
        at = strstr(text, attr);
        if (at) {
            char around[200];
            snprintf(around, sizeof around, "%.*s", (int)(strlen(at) < 160 ? strlen(at) : 160),
                     at > text + 40 ? at - 40 : text);
            free(text);
            fail_msg("%s, %s: the deleted configuration's id is still in the file: ...%s...", design, edit, around);
        }
        free(text);
    }
    og_ork_free(back);
}

/* The view without configuration `c` (the simulations that named it keep its id: they name nothing). */
static void without(design_view *v, int c)
{
    memmove(&v->c[c], &v->c[c + 1], (size_t)(v->count - c - 1) * sizeof v->c[0]);
    v->count--;
}

/* Returns the edits saved. */
static int edit_configs(const char *path, const char *design)
{
    og_ork *o = load(path);
    design_view before;
    int n, c, edits = 0;
    view_of(o, &before);
    n = before.count;
    og_ork_free(o);
    for (c = 0; c < n; c++) {
        design_view want = before;
        char edit[96], name[64];
        og_rocket *r;
        og_error err;
        int i;

        /* GIVEN configuration c WHEN deleted THEN the others read back as they were, the default follows */
        o = load(path);
        r = og_ork_rocket(o);
        snprintf(edit, sizeof edit, "delete configuration %d", c + 1);
        assert_int_equal(og_rocket_remove_config(r, c), OG_OK);
        reindex_sims(o, &before);
        without(&want, c);
        if (r->default_config >= 0)
            snprintf(want.default_id, sizeof want.default_id, "%s", og_rocket_text(r, r->configs[r->default_config].id));
        else
            want.default_id[0] = 0;
        save_and_check(o, &want, before.c[c].id, design, edit);
        og_ork_free(o);
        edits++;

        /* WHEN renamed THEN the new name reads back, nothing else changes */
        o = load(path);
        r = og_ork_rocket(o);
        want = before;
        snprintf(name, sizeof name, "Renamed <%d> & co", c + 1);
        snprintf(edit, sizeof edit, "rename configuration %d", c + 1);
        assert_int_equal(og_rocket_set_config_name(r, c, name, &err), OG_OK);
        snprintf(want.c[c].name, sizeof want.c[c].name, "%s", name);
        save_and_check(o, &want, NULL, design, edit);
        /* and the name removed again in the same document */
        assert_int_equal(og_rocket_set_config_name(r, c, "", &err), OG_OK);
        want.c[c].name[0] = 0;
        save_and_check(o, &want, NULL, design, "rename, then the name removed");
        og_ork_free(o);
        edits += 2;

        /* WHEN deleted and a new one added in the same save (as many configurations as before) THEN the
         * new one has its own element and the others theirs */
        o = load(path);
        r = og_ork_rocket(o);
        want = before;
        snprintf(edit, sizeof edit, "delete configuration %d, add one", c + 1);
        assert_int_equal(og_rocket_remove_config(r, c), OG_OK);
        assert_int_equal(og_rocket_add_config(r, "0000aaaa-test-4000-8000-000000000001", &i, &err), OG_OK);
        assert_int_equal(og_rocket_set_config_name(r, i, "Added", &err), OG_OK);
        reindex_sims(o, &before);
        without(&want, c);
        snprintf(want.c[want.count].id, sizeof want.c[0].id, "0000aaaa-test-4000-8000-000000000001");
        snprintf(want.c[want.count].name, sizeof want.c[0].name, "Added");
        want.c[want.count].motors[0] = 0;
        want.count++;
        if (r->default_config >= 0)
            snprintf(want.default_id, sizeof want.default_id, "%s", og_rocket_text(r, r->configs[r->default_config].id));
        else
            want.default_id[0] = 0;
        save_and_check(o, &want, before.c[c].id, design, edit);
        og_ork_free(o);
        edits++;
    }
    return edits;
}

static void test_bundled_design(void **state)
{
    int n;
    (void)state;
    n = edit_configs(OG_SOURCE_DIR "/designs/simple.ork", "simple.ork");
    print_message("simple.ork: %d configuration edits saved and compared\n", n);
    assert_int_equal(n, 3 * 4);
}

static void test_reference_designs(void **state)
{
    size_t i;
    int total = 0;
    (void)state;
    if (!og_test_shared_dir()) {
        print_message("skipped: ../shared/reference is absent\n");
        skip();
    }
    for (i = 0; i < og_test_design_count; i++) {
        char path[512];
        int n;
        snprintf(path, sizeof path, "%s/reference/designs/%s", og_test_shared_dir(), og_test_designs[i]);
        n = edit_configs(path, og_test_designs[i]);
        print_message("%-42s %3d configuration edits saved and compared\n", og_test_designs[i], n);
        total += n;
    }
    assert_true(total > 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bundled_design),
        cmocka_unit_test(test_reference_designs),
    };
    return cmocka_run_group_tests(tests, setup, teardown);
}
