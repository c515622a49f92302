/* The table of a free-form fin set's outline: its points below the fin set's parameters on the Design
 * screen, each row a point (x aft of the root's leading edge, y out from the root), with keys to edit
 * one (both coordinates, units allowed: "1.2 in, 30 mm"), add one midway to the next, delete one and
 * move one up or down. Every change is made on a copy of the design and checked as the library checks
 * a loaded outline (og_component_validate: from (0,0), on the root line at the end, nothing below the
 * root, no crossing edges, an area), with the reader's limit of 2.5 m on a coordinate (OpenRocket cuts
 * longer ones, ork-read.c accept_finpoints) refused instead of cut; a change that passes replaces the
 * design and leaves a snapshot for undo, one that does not is refused with the library's reason. The
 * side view draws the outline as it is after each change, the selected point marked. */
#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "fields.h"
#include "finpoints.h"

/* The longest coordinate OpenRocket keeps (its reader cuts longer ones to it), m. */
#define MAX_COORDINATE 2.5

static og_rocket *rocket(og_tui *t)
{
    return og_doc_rocket(t);
}

int og_finpoints_count(og_tui *t, uint16_t k)
{
    const og_component *c = og_rocket_get_const(rocket(t), k);
    int count = 0;
    if (!c || c->kind != OG_KIND_FREEFORM_FINS)
        return 0;
    (void)og_rocket_fin_points(rocket(t), k, &count);
    return count;
}

int og_finpoints_selected(og_tui *t)
{
    uint16_t k = t->design.selected;
    const og_component *c = og_rocket_get_const(rocket(t), k);
    int fields, points = og_finpoints_count(t, k), i;
    if (!c || !points)
        return -1;
    (void)og_tui_component_fields((og_kind)c->kind, &fields);
    i = t->design.field - fields;
    return i >= 0 && i < points ? i : -1;
}

/* The row of point i of the selected component. */
static void select_point(og_tui *t, int i)
{
    int fields;
    (void)og_tui_component_fields(OG_KIND_FREEFORM_FINS, &fields);
    t->design.field = fields + i;
}

/* The library's message without the component it names (the table shows it), the file's element
 * name, the index it counts from 0 and its SI figure: "finpoints must not go below the root (point
 * index) (is 2)" becomes "the outline must not go below the root". */
static void clean_message(const char *in, char *out, size_t size)
{
    static const char *const cuts[] = { " (is ", " (point index)", " (segment index)", "; " };
    const char *s = strstr(in, "': ");
    size_t n, i;
    s = s ? s + 3 : in;
    if (!strncmp(s, "finpoints ", 10))
        s += 10;
    n = strlen(s);
    for (i = 0; i < sizeof cuts / sizeof cuts[0]; i++) {
        const char *at = strstr(s, cuts[i]);
        if (at && (size_t)(at - s) < n)
            n = (size_t)(at - s);
    }
    snprintf(out, size, "the outline %.*s", (int)n, s);
}

/* Replaces the outline of the selected fin set by pts[0..n) if it passes the checks: 0, or -1 with
 * the reason in msg. `select` is the point to select after it. */
static int apply(og_tui *t, const og_fin_point *pts, int n, const char *label, int select, char *msg, size_t size)
{
    uint16_t k = t->design.selected;
    og_rocket *e = malloc(sizeof *e);
    og_error err;
    int i;
    if (!e) {
        snprintf(msg, size, "out of memory");
        return -1;
    }
    for (i = 0; i < n; i++)
        if (fabs((double)pts[i].x) > MAX_COORDINATE || fabs((double)pts[i].y) > MAX_COORDINATE) {
            char a[32];
            snprintf(msg, size, "point %d: a coordinate over %s (OpenRocket cuts it to that)", i + 1,
                     og_unit_format(&t->units, OG_U_LENGTH, MAX_COORDINATE, 1, a, sizeof a));
            free(e);
            return -1;
        }
    memcpy(e, rocket(t), sizeof *e);
    if (og_rocket_set_fin_points(e, k, pts, n, &err) != OG_OK ||
        og_component_validate(e, &e->components[k], &err) != OG_OK) {
        char m[OG_MAX_MESSAGE];
        clean_message(err.message, m, sizeof m);
        snprintf(msg, size, "%s", m);
        free(e);
        return -1;
    }
    og_doc_begin_edit(t, label);
    memcpy(rocket(t), e, sizeof *e);
    select_point(t, select);
    og_doc_end_edit(t);
    free(e);
    return 0;
}

/* A copy of the outline of the selected fin set into pts (OG_MAX_FIN_POINTS); returns its count. */
static int outline(og_tui *t, og_fin_point *pts)
{
    int n = 0;
    const og_fin_point *p = og_rocket_fin_points(rocket(t), t->design.selected, &n);
    if (!p || n < 0 || n > OG_MAX_FIN_POINTS)
        return 0;
    memcpy(pts, p, (size_t)n * sizeof *pts);
    return n;
}

static const char *fin_name(og_tui *t)
{
    return og_rocket_text(rocket(t), rocket(t)->components[t->design.selected].name);
}

/* ==== editing a point ================================================================================== */

/* Reads "x, y" (or "x; y"), each a length with or without its unit. */
static int parse_point(og_tui *t, const char *text, og_fin_point *p, char *msg, size_t size)
{
    const char *sep = strchr(text, ',');
    char first[128];
    double x, y;
    if (!sep)
        sep = strchr(text, ';');
    if (!sep) {
        snprintf(msg, size, "type both coordinates, x then y, with a comma: 25 mm, 40 mm");
        return -1;
    }
    snprintf(first, sizeof first, "%.*s", (int)(sep - text), text);
    if (og_unit_parse(&t->units, OG_U_LENGTH, first, &x, msg, size) != 0 ||
        og_unit_parse(&t->units, OG_U_LENGTH, sep + 1, &y, msg, size) != 0)
        return -1;
    p->x = (og_real)x;
    p->y = (og_real)y;
    return 0;
}

static int accept_point(og_tui *t, const char *text)
{
    og_fin_point pts[OG_MAX_FIN_POINTS], p;
    int i = og_finpoints_selected(t), n = outline(t, pts);
    char msg[400], label[96], a[32], b[32];
    if (i < 0 || i >= n)
        return 0;
    if (!strcmp(text, t->prompt.initial)) {
        og_tui_message(t, 0, "point %d unchanged", i + 1);
        return 0;
    }
    if (parse_point(t, text, &p, msg, sizeof msg) != 0) {
        og_prompt_error(t, "%s", msg);
        return 1;
    }
    pts[i] = p;
    snprintf(label, sizeof label, "point %d of %s", i + 1, fin_name(t));
    if (apply(t, pts, n, label, i, msg, sizeof msg) != 0) {
        og_prompt_error(t, "refused: point %d at (%s, %s): %s", i + 1,
                        og_unit_format(&t->units, OG_U_LENGTH, (double)p.x, 1, a, sizeof a),
                        og_unit_format(&t->units, OG_U_LENGTH, (double)p.y, 1, b, sizeof b), msg);
        return 1;
    }
    og_tui_message(t, 0, "point %d = (%s, %s)", i + 1, og_unit_format(&t->units, OG_U_LENGTH, (double)p.x, 1, a, sizeof a),
                   og_unit_format(&t->units, OG_U_LENGTH, (double)p.y, 1, b, sizeof b));
    return 0;
}

static int edit_point(og_tui *t)
{
    og_fin_point pts[OG_MAX_FIN_POINTS];
    int i = og_finpoints_selected(t), n = outline(t, pts);
    char start[96], label[160];
    if (i < 0 || i >= n)
        return 0;
    if (i == 0) {
        og_tui_message(t, 1, "point 1 is the root's leading edge and stays at (0, 0): the fin set's Position moves "
                       "the fin");
        return OG_TUI_REDRAW;
    }
    snprintf(start, sizeof start, "%.6g, %.6g", og_unit_from_si(&t->units, OG_U_LENGTH, (double)pts[i].x),
             og_unit_from_si(&t->units, OG_U_LENGTH, (double)pts[i].y));
    snprintf(label, sizeof label, "Point %d: x, y [%s]", i + 1, og_unit_name(&t->units, OG_U_LENGTH));
    og_prompt_open(t, label, start, accept_point);
    return OG_TUI_REDRAW;
}

/* ==== adding, deleting and moving points ================================================================= */

static int add_point(og_tui *t)
{
    og_fin_point pts[OG_MAX_FIN_POINTS];
    int i = og_finpoints_selected(t), n = outline(t, pts), at;
    char msg[400], label[96];
    if (i < 0)
        return 0;
    if (n >= OG_MAX_FIN_POINTS) {
        og_tui_message(t, 1, "an outline has at most %d points (OG_MAX_FIN_POINTS)", OG_MAX_FIN_POINTS);
        return OG_TUI_REDRAW;
    }
    /* after the selected point, midway to the next (the outline unchanged until the new point is
     * moved); after the last point, which ends the root, it goes before it */
    at = i + 1 < n ? i + 1 : n - 1;
    memmove(pts + at + 1, pts + at, (size_t)(n - at) * sizeof *pts);
    pts[at].x = (og_real)(((double)pts[at - 1].x + (double)pts[at + 1].x) / 2);
    pts[at].y = (og_real)(((double)pts[at - 1].y + (double)pts[at + 1].y) / 2);
    snprintf(label, sizeof label, "add point %d to %s", at + 1, fin_name(t));
    if (apply(t, pts, n + 1, label, at, msg, sizeof msg) != 0) {
        og_tui_message(t, 1, "refused: %s", msg);
        return OG_TUI_REDRAW;
    }
    og_tui_message(t, 0, "point %d added midway between points %d and %d (Enter moves it)", at + 1, at, at + 2);
    return OG_TUI_REDRAW;
}

static int delete_point(og_tui *t)
{
    og_fin_point pts[OG_MAX_FIN_POINTS];
    int i = og_finpoints_selected(t), n = outline(t, pts);
    char msg[400], label[96];
    if (i < 0)
        return 0;
    if (i == 0) {
        og_tui_message(t, 1, "point 1, the root's leading edge, cannot be deleted");
        return OG_TUI_REDRAW;
    }
    if (n <= 3) {
        og_tui_message(t, 1, "an outline needs 3 points at least");
        return OG_TUI_REDRAW;
    }
    memmove(pts + i, pts + i + 1, (size_t)(n - i - 1) * sizeof *pts);
    snprintf(label, sizeof label, "delete point %d of %s", i + 1, fin_name(t));
    if (apply(t, pts, n - 1, label, i < n - 1 ? i : n - 2, msg, sizeof msg) != 0) {
        og_tui_message(t, 1, "refused: without point %d the outline %s", i + 1, msg);
        return OG_TUI_REDRAW;
    }
    og_tui_message(t, 0, "point %d deleted (u undoes)", i + 1);
    return OG_TUI_REDRAW;
}

static int move_point(og_tui *t, int dir)
{
    og_fin_point pts[OG_MAX_FIN_POINTS], p;
    int i = og_finpoints_selected(t), n = outline(t, pts), j = i + dir;
    char msg[400], label[96];
    if (i < 0)
        return 0;
    if (i == 0 || j == 0) {
        og_tui_message(t, 1, "point 1, the root's leading edge, stays first");
        return OG_TUI_REDRAW;
    }
    if (j >= n) {
        og_tui_message(t, 1, "point %d is the last already", i + 1);
        return OG_TUI_REDRAW;
    }
    p = pts[i];
    pts[i] = pts[j];
    pts[j] = p;
    snprintf(label, sizeof label, "move point %d of %s %s", i + 1, fin_name(t), dir < 0 ? "up" : "down");
    if (apply(t, pts, n, label, j, msg, sizeof msg) != 0) {
        og_tui_message(t, 1, "refused: point %d %s: %s", i + 1, dir < 0 ? "up" : "down", msg);
        return OG_TUI_REDRAW;
    }
    og_tui_message(t, 0, "point %d is point %d now", i + 1, j + 1);
    return OG_TUI_REDRAW;
}

static int move_up(og_tui *t) { return move_point(t, -1); }
static int move_down(og_tui *t) { return move_point(t, 1); }

/* The table's keys: they apply when the selected row of the parameters is a point (else the Design
 * screen's own keys do). Listed on the help screen. */
const og_tui_key finpoints_keys[] = {
    { '\r', "Enter", "edit the point: x, y (units allowed: 1.2 in, 30 mm)", edit_point },
    { OG_KFN(KEY_ENTER), "Enter", NULL, edit_point },
    { 'a', "a", "add a point after the selected one, midway to the next", add_point },
    { '+', "+", NULL, add_point },
    { OG_KFN(KEY_IC), "Ins", NULL, add_point },
    { 'd', "d", "delete the point", delete_point },
    { '-', "-", NULL, delete_point },
    { OG_KFN(KEY_DC), "Del", NULL, delete_point },
    { 'K', "K", "move the point up the outline (swap with the one before)", move_up },
    { 'J', "J", "move the point down the outline", move_down },
    { 0, NULL, NULL, NULL },
};

int og_finpoints_key(og_tui *t, int key)
{
    if (t->design.focus != 1 || og_finpoints_selected(t) < 0)
        return 0;
    return og_tui_keytable_run(t, finpoints_keys, key);
}
