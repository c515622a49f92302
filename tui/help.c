/* The help screen: every key of every screen, from the key tables themselves. */
#include <stdio.h>
#include <string.h>
#include "draw.h"
#include "finpoints.h"

typedef struct line {
    const char *section;
    const og_tui_key *key;
    const og_tui_key *table;
} line;

/* The key's name with those of the other keys bound to the same action without help of their own
 * ("Up, k"). */
static void key_names(const line *l, char *buf, size_t size)
{
    const og_tui_key *k;
    size_t used = (size_t)snprintf(buf, size, "%s", l->key->name);
    for (k = l->table; k && k->key && used < size; k++)
        if (k != l->key && !k->help && k->action == l->key->action && strcmp(k->name, l->key->name))
            used += (size_t)snprintf(buf + used, size - used, ", %s", k->name);
}

/* Lists the help lines: a section title (key NULL), then its keys; returns how many. */
static int lines(line *out, int max)
{
    int n = 0, s;
    const og_tui_key *k;
    struct { const char *title; const og_tui_key *keys; } sections[OG_SCREEN_COUNT + 4];
    int count = 0;
    sections[count].title = "Everywhere";
    sections[count++].keys = global_keys;
    for (s = 0; s < OG_SCREEN_COUNT; s++) {
        const og_screen *sc = og_tui_screen((og_screen_id)s);
        sections[count].title = sc->name;
        sections[count++].keys = sc->keys;
    }
    sections[count].title = "Design: a free-form fin set's outline (its point rows)";
    sections[count++].keys = finpoints_keys;
    sections[count].title = "Typing a value";
    sections[count++].keys = prompt_keys;
    sections[count].title = "Menus";
    sections[count++].keys = menu_keys;
    for (s = 0; s < count; s++) {
        if (n < max) {
            out[n].section = sections[s].title;
            out[n++].key = NULL;
        }
        for (k = sections[s].keys; k && k->key; k++)
            if (k->help && n < max) {
                out[n].section = NULL;
                out[n].table = sections[s].keys;
                out[n++].key = k;
            }
    }
    return n;
}

static int back(og_tui *t)
{
    og_tui_show(t, t->help.back);
    return OG_TUI_REDRAW;
}

static int up(og_tui *t)
{
    if (t->help.top > 0)
        t->help.top--;
    return OG_TUI_REDRAW;
}

static int down(og_tui *t)
{
    t->help.top++;
    return OG_TUI_REDRAW;
}

static int page_up(og_tui *t)
{
    t->help.top = t->help.top > 10 ? t->help.top - 10 : 0;
    return OG_TUI_REDRAW;
}

static int page_down(og_tui *t)
{
    t->help.top += 10;
    return OG_TUI_REDRAW;
}

const og_tui_key help_keys[] = {
    { OG_KEY_ESC, "Esc", "back to the screen before", back },
    { 'q', "q", NULL, back },
    { '?', "?", NULL, back },
    { OG_KFN(KEY_F(1)), "F1", NULL, back },
    { OG_KFN(KEY_UP), "Up", "scroll up", up },
    { 'k', "k", NULL, up },
    { OG_KFN(KEY_DOWN), "Down", "scroll down", down },
    { 'j', "j", NULL, down },
    { ' ', "Space", "page down", page_down },
    { OG_KFN(KEY_NPAGE), "PgDn", NULL, page_down },
    { OG_KFN(KEY_PPAGE), "PgUp", "page up", page_up },
    { 0, NULL, NULL, NULL },
};

void help_init(og_tui *t)
{
    t->help.top = 0;
}

int help_key(og_tui *t, int key)
{
    return og_tui_keytable_run(t, help_keys, key);
}

void help_draw(og_tui *t, og_area a)
{
    line l[256];
    int n = lines(l, 256), i, y = a.top + 1, cols = a.cols >= 120 ? 2 : 1, per, c;
    og_put(t, a.top, a.left, a.cols, R_HEADER, 1,
           " Keys (arrows or vi keys move; Tab switches panes; Enter edits; typed values take units: 25 mm, 1 in, 3 oz)");
    per = (n + cols - 1) / cols;
    if (t->help.top > per - (a.rows - 1))
        t->help.top = per - (a.rows - 1) > 0 ? per - (a.rows - 1) : 0;
    for (c = 0; c < cols; c++) {
        int x = a.left + c * (a.cols / cols), w = a.cols / cols - 1;
        y = a.top + 1;
        for (i = c * per + t->help.top; i < (c + 1) * per && i < n && y < a.top + a.rows; i++, y++) {
            if (l[i].section)
                og_putf(t, y, x, w, R_TAB_ACTIVE, 1, " %s", l[i].section);
            else {
                char names[64];
                key_names(&l[i], names, sizeof names);
                og_putf(t, y, x, w, R_NORMAL, 1, "   %-14s %s", names, l[i].key->help);
            }
        }
    }
}
