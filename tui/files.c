/* The Files screen: the document's file, format and container, the warnings met reading it; open,
 * save, save as (atomic and lossless: the .ork writer keeps what ogive does not model), and a new
 * design from a template. Unsaved changes are asked about before they would be lost. */
#include <stdio.h>
#include <string.h>
#include "draw.h"

static int accept_save_as(og_tui *t, const char *path)
{
    og_error err;
    if (!path[0]) {
        og_prompt_error(t, "type a file name");
        return 1;
    }
    if (og_doc_save(t, path, &err) != OG_OK) {
        og_prompt_error(t, "%s", err.message);
        return 1;
    }
    og_tui_message(t, 0, "saved %s", t->doc.path);
    return 0;
}

static int save_as(og_tui *t)
{
    og_prompt_open(t, "Save as", t->doc.path, accept_save_as);
    t->prompt.complete_paths = 1;
    return OG_TUI_REDRAW;
}

static void on_changed_choice(og_tui *t, int index)
{
    og_error err;
    char path[sizeof t->doc.path];
    switch (t->menu.values[index]) {
    case 'o':
        if (og_doc_save(t, t->doc.path, &err) != OG_OK)
            og_tui_message(t, 1, "%s", err.message);
        else
            og_tui_message(t, 0, "saved %s (over the other program's changes)", t->doc.path);
        break;
    case 's':
        save_as(t);
        break;
    case 'r':
        snprintf(path, sizeof path, "%s", t->doc.path);
        if (og_doc_open(t, path, &err) != OG_OK)
            og_tui_message(t, 1, "%s", err.message);
        else
            og_tui_message(t, 0, "reloaded %s as it is on disk (the edits made here are gone)", path);
        break;
    default:
        og_tui_message(t, 0, "not saved");
        break;
    }
}

/* The file changed on disk since it was opened or saved here (another program wrote it): asks before
 * the save would overwrite that. Returns 1 when it asked. */
static int ask_changed_on_disk(og_tui *t)
{
    char title[200];
    if (!og_doc_changed_on_disk(t))
        return 0;
    snprintf(title, sizeof title, "%.120s changed on disk since it was opened", t->doc.path);
    og_menu_open(t, title, on_changed_choice);
    og_menu_add(t, "Overwrite it with the design here", 'o', 'o');
    og_menu_add(t, "Save elsewhere (Save as)", 's', 's');
    og_menu_add(t, "Reload it from disk (the edits here are lost)", 'r', 'r');
    og_menu_add(t, "Cancel", 'c', 'c');
    return 1;
}

int og_tui_files_save(og_tui *t)
{
    og_error err;
    if (!t->doc.path[0])
        return save_as(t);
    if (ask_changed_on_disk(t))
        return OG_TUI_REDRAW;
    if (og_doc_save(t, t->doc.path, &err) != OG_OK)
        og_tui_message(t, 1, "%s", err.message);
    else
        og_tui_message(t, 0, "saved %s", t->doc.path);
    return OG_TUI_REDRAW;
}

static int accept_open(og_tui *t, const char *path)
{
    if (!path[0]) {
        og_prompt_error(t, "type a file name");
        return 1;
    }
    snprintf(t->pending_path, sizeof t->pending_path, "%s", path);
    t->pending_quit = t->pending_new = 0;
    t->pending_open = 1;
    og_tui_confirm_discard(t);
    return 0;
}

int og_tui_files_open(og_tui *t)
{
    char start[4096];
    const char *slash = strrchr(t->doc.path, '/');
    if (slash)
        snprintf(start, sizeof start, "%.*s", (int)(slash - t->doc.path + 1), t->doc.path);
    else
        start[0] = 0;
    og_prompt_open(t, "Open .ork file (Tab completes)", start, accept_open);
    t->prompt.complete_paths = 1;
    return OG_TUI_REDRAW;
}

static void on_template(og_tui *t, int index)
{
    t->pending_quit = t->pending_open = 0;
    t->pending_new = t->menu.values[index] + 1;
    og_tui_confirm_discard(t);
}

static int new_design(og_tui *t)
{
    int i;
    og_menu_open(t, "New design from a template", on_template);
    for (i = 0; i < og_doc_template_count(); i++)
        og_menu_add(t, og_doc_template_name(i), '1' + i, i);
    return OG_TUI_REDRAW;
}

static int save(og_tui *t) { return og_tui_files_save(t); }
static int open_file(og_tui *t) { return og_tui_files_open(t); }

static int (*const actions[])(og_tui *) = { open_file, save, save_as, new_design };
static const char *const labels[] = { "o  Open a file...", "s  Save", "a  Save as...", "n  New design from a template..." };
#define ACTIONS ((int)(sizeof actions / sizeof actions[0]))

static int up(og_tui *t)
{
    if (t->files.row > 0)
        t->files.row--;
    return OG_TUI_REDRAW;
}

static int down(og_tui *t)
{
    if (t->files.row < ACTIONS - 1)
        t->files.row++;
    return OG_TUI_REDRAW;
}

static int enter(og_tui *t)
{
    return actions[t->files.row](t);
}

const og_tui_key files_keys[] = {
    { 'o', "o", "open a .ork file (Tab completes names)", open_file },
    { 's', "s", "save to the same file", save },
    { 'a', "a", "save as another file", save_as },
    { 'n', "n", "new design from a template", new_design },
    { OG_KFN(KEY_UP), "Up", "previous action", up },
    { 'k', "k", NULL, up },
    { OG_KFN(KEY_DOWN), "Down", "next action", down },
    { 'j', "j", NULL, down },
    { '\r', "Enter", "do the selected action", enter },
    { OG_KFN(KEY_ENTER), "Enter", NULL, enter },
    { 0, NULL, NULL, NULL },
};

void files_init(og_tui *t)
{
    (void)t;
}

int files_key(og_tui *t, int key)
{
    return og_tui_keytable_run(t, files_keys, key);
}

void files_draw(og_tui *t, og_area a)
{
    og_ork *ork = t->doc.ork;
    og_rocket *r = og_doc_rocket(t);
    int y = a.top, i, n;
    static const char *const containers[] = { "plain XML", "gzip", "ZIP" };
    og_put(t, y++, a.left, a.cols, R_HEADER, 1, " File");
    og_putf(t, y++, a.left, a.cols, R_NORMAL, 1, "  %s%s", t->doc.path[0] ? t->doc.path : "(a new design, not saved yet)",
            og_doc_dirty(t) ? "  (changed)" : "");
    og_putf(t, y++, a.left, a.cols, R_NORMAL, 1, "  OpenRocket format %s, %s; %d components, %d configurations, %d simulations",
            og_ork_version(ork), containers[og_ork_container(ork) <= OG_CONTAINER_ZIP ? og_ork_container(ork) : 0],
            (int)r->count, r->config_count, t->sim_count);
    og_putf(t, y++, a.left, a.cols, R_DIM, 1, "  undo: %d steps%s%s  redo: %d", t->doc.undo_count,
            og_doc_undo_label(t) ? ", last: " : "", og_doc_undo_label(t) ? og_doc_undo_label(t) : "", t->doc.redo_count);
    y++;
    og_put(t, y++, a.left, a.cols, R_HEADER, 1, " Actions");
    for (i = 0; i < ACTIONS; i++)
        og_putf(t, y++, a.left, a.cols, i == t->files.row ? R_SELECT : R_NORMAL, 1, "%s %s", i == t->files.row ? ">" : " ",
                labels[i]);
    y++;
    og_put(t, y++, a.left, a.cols, R_HEADER, 1, " Saving");
    og_put(t, y++, a.left, a.cols, R_DIM, 1,
           "  atomic (temporary file, then rename); lossless: what ogive does not model");
    og_put(t, y++, a.left, a.cols, R_DIM, 1, "  is written back as read; simulations, their launch conditions and those");
    og_put(t, y++, a.left, a.cols, R_DIM, 1, "  added here are saved too (marked outdated when the design changed)");
    y++;
    n = og_ork_warning_count(ork);
    og_putf(t, y++, a.left, a.cols, R_HEADER, 1, " Warnings met reading the file: %d", n);
    for (i = 0; i < n && y < a.top + a.rows; i++)
        og_putf(t, y++, a.left, a.cols, R_WARN, 1, "  %s", og_ork_warning(ork, i));
}
