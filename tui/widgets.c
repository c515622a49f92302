/* The modal widgets: a one-line prompt at the bottom of the screen (with presets and file-name
 * completion) and a menu in a box. While one is open it takes every key. */
#include <ctype.h>
#include <dirent.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wchar.h>
#include "draw.h"

/* ==== prompt ============================================================================================= */

const og_tui_key prompt_keys[] = {
    { '\r', "Enter", "accept the value (a wrong one is refused with the reason)", NULL },
    { OG_KEY_ESC, "Esc, Ctrl-G", "cancel", NULL },
    { OG_KFN(KEY_UP), "Up, Down", "cycle through the presets of the parameter", NULL },
    { '\t', "Tab", "complete a file name", NULL },
    { OG_KFN(KEY_LEFT), "Left, Right", "move in the text (also Ctrl-B, Ctrl-F)", NULL },
    { OG_KFN(KEY_HOME), "Home, End", "start and end of the text (also Ctrl-A, Ctrl-E)", NULL },
    { OG_CTRL('u'), "Ctrl-U", "clear the text before the cursor", NULL },
    { OG_CTRL('k'), "Ctrl-K", "clear the text after the cursor", NULL },
    { OG_KFN(KEY_BACKSPACE), "Backspace, Del", "delete a character", NULL },
    { 0, NULL, NULL, NULL },
};

const og_tui_key menu_keys[] = {
    { OG_KFN(KEY_UP), "Up, Down, j, k", "choose", NULL },
    { '\r', "Enter, Space", "take the choice (or its letter)", NULL },
    { OG_KEY_ESC, "Esc, q", "close the menu", NULL },
    { 'A', "A-Z", "to the next item starting with that letter", NULL },
    { 0, NULL, NULL, NULL },
};

static void set_text(og_prompt *p, const char *s)
{
    mbstate_t st;
    size_t n;
    const char *src = s;
    memset(&st, 0, sizeof st);
    n = mbsrtowcs(p->text, &src, OG_PROMPT_MAX - 1, &st);
    if (n == (size_t)-1) {
        /* not valid in this locale: take the bytes as they are */
        for (n = 0; s[n] && n < OG_PROMPT_MAX - 1; n++)
            p->text[n] = (wchar_t)(unsigned char)s[n];
    }
    p->text[n] = 0;
    p->len = p->cursor = (int)n;
}

static void get_text(const og_prompt *p, char *buf, size_t size)
{
    mbstate_t st;
    const wchar_t *src = p->text;
    size_t n;
    memset(&st, 0, sizeof st);
    n = wcsrtombs(buf, &src, size - 1, &st);
    if (n == (size_t)-1) {
        int i;
        for (i = 0; i < p->len && (size_t)i < size - 1; i++)
            buf[i] = p->text[i] < 0x80 ? (char)p->text[i] : '?';
        n = (size_t)i;
    }
    buf[n] = 0;
}

void og_prompt_open(og_tui *t, const char *label, const char *initial, og_prompt_accept accept)
{
    og_prompt *p = &t->prompt;
    memset(p, 0, sizeof *p);
    p->active = 1;
    snprintf(p->label, sizeof p->label, "%s", label);
    snprintf(p->initial, sizeof p->initial, "%s", initial ? initial : "");
    set_text(p, initial ? initial : "");
    p->accept = accept;
    p->preset_pos = -1;
    t->redraw = 1;
}

void og_prompt_add_preset(og_tui *t, const char *text, const char *label)
{
    og_prompt *p = &t->prompt;
    if (p->preset_count >= 16)
        return;
    snprintf(p->presets[p->preset_count], sizeof p->presets[0], "%s", text);
    snprintf(p->preset_labels[p->preset_count], sizeof p->preset_labels[0], "%s", label ? label : "");
    p->preset_count++;
}

void og_prompt_error(og_tui *t, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(t->message, sizeof t->message, fmt, ap);
    va_end(ap);
    t->message_error = 1;
    clock_gettime(CLOCK_MONOTONIC, &t->message_time);
}

/* Tab: completes the file name before the cursor as far as it is common to the matches. */
static void complete(og_tui *t)
{
    og_prompt *p = &t->prompt;
    char text[OG_PROMPT_MAX * 4], dir[OG_PROMPT_MAX * 4], best[1024] = "";
    const char *slash, *base;
    DIR *d;
    struct dirent *e;
    int matches = 0;
    size_t blen = 0;
    get_text(p, text, sizeof text);
    slash = strrchr(text, '/');
    if (slash) {
        snprintf(dir, sizeof dir, "%.*s", (int)(slash - text + 1), text);
        base = slash + 1;
    } else {
        snprintf(dir, sizeof dir, "./");
        base = text;
    }
    d = opendir(dir);
    if (!d)
        return;
    while ((e = readdir(d)) != NULL) {
        if (strncmp(e->d_name, base, strlen(base)) || !strcmp(e->d_name, ".") || !strcmp(e->d_name, ".."))
            continue;
        if (e->d_name[0] == '.' && base[0] != '.')
            continue;
        if (!matches++) {
            snprintf(best, sizeof best, "%s", e->d_name);
            blen = strlen(best);
        } else {
            size_t i = 0;
            while (i < blen && best[i] == e->d_name[i])
                i++;
            blen = i;
            best[blen] = 0;
        }
    }
    closedir(d);
    if (matches) {
        char full[OG_PROMPT_MAX * 4];
        snprintf(full, sizeof full, "%s%s", slash ? dir : "", best);
        if (matches == 1) {
            /* a directory gets its slash */
            DIR *sub = opendir(full);
            if (sub) {
                closedir(sub);
                if (strlen(full) + 1 < sizeof full)
                    strcat(full, "/");
            }
        }
        set_text(p, full);
        snprintf(p->hint, sizeof p->hint, "%d match%s", matches, matches == 1 ? "" : "es");
    } else
        snprintf(p->hint, sizeof p->hint, "no match");
}

int og_prompt_key(og_tui *t, int key)
{
    og_prompt *p = &t->prompt;
    p->hint[0] = 0;
    if (key == OG_KEY_ESC || key == OG_CTRL('g') || key == OG_CTRL('c')) {
        p->active = 0;
        og_tui_message(t, 0, "cancelled");
        return OG_TUI_REDRAW;
    }
    if (key == '\r' || key == '\n' || key == OG_KFN(KEY_ENTER)) {
        char text[OG_PROMPT_MAX * 4];
        og_prompt_accept accept = p->accept;
        get_text(p, text, sizeof text);
        p->active = 0;
        if (accept && accept(t, text) != 0) {
            p->active = 1; /* stays open: the callback said why */
        }
        return OG_TUI_REDRAW;
    }
    if (key == OG_KFN(KEY_LEFT) || key == OG_CTRL('b')) {
        if (p->cursor > 0)
            p->cursor--;
    } else if (key == OG_KFN(KEY_RIGHT) || key == OG_CTRL('f')) {
        if (p->cursor < p->len)
            p->cursor++;
    } else if (key == OG_KFN(KEY_HOME) || key == OG_CTRL('a')) {
        p->cursor = 0;
    } else if (key == OG_KFN(KEY_END) || key == OG_CTRL('e')) {
        p->cursor = p->len;
    } else if (key == OG_KFN(KEY_BACKSPACE) || key == 127 || key == 8) {
        if (p->cursor > 0) {
            memmove(p->text + p->cursor - 1, p->text + p->cursor, (size_t)(p->len - p->cursor + 1) * sizeof(wchar_t));
            p->cursor--;
            p->len--;
        }
    } else if (key == OG_KFN(KEY_DC) || key == OG_CTRL('d')) {
        if (p->cursor < p->len) {
            memmove(p->text + p->cursor, p->text + p->cursor + 1, (size_t)(p->len - p->cursor) * sizeof(wchar_t));
            p->len--;
        }
    } else if (key == OG_CTRL('u')) {
        memmove(p->text, p->text + p->cursor, (size_t)(p->len - p->cursor + 1) * sizeof(wchar_t));
        p->len -= p->cursor;
        p->cursor = 0;
    } else if (key == OG_CTRL('k')) {
        p->text[p->cursor] = 0;
        p->len = p->cursor;
    } else if ((key == OG_KFN(KEY_UP) || key == OG_KFN(KEY_DOWN)) && p->preset_count > 0) {
        int dir = key == OG_KFN(KEY_UP) ? -1 : 1;
        if (p->preset_pos < 0)
            p->preset_pos = dir > 0 ? 0 : p->preset_count - 1;
        else
            p->preset_pos = (p->preset_pos + dir + p->preset_count) % p->preset_count;
        set_text(p, p->presets[p->preset_pos]);
        snprintf(p->hint, sizeof p->hint, "preset %d/%d: %s", p->preset_pos + 1, p->preset_count,
                 p->preset_labels[p->preset_pos]);
    } else if (key == '\t' && p->complete_paths) {
        complete(t);
    } else if (key > 0 && key < OG_KEY_FN && key >= ' ' && key != 127) {
        if (p->len < OG_PROMPT_MAX - 1) {
            memmove(p->text + p->cursor + 1, p->text + p->cursor, (size_t)(p->len - p->cursor + 1) * sizeof(wchar_t));
            p->text[p->cursor++] = (wchar_t)key;
            p->len++;
        }
    }
    return OG_TUI_REDRAW;
}

void og_prompt_draw(og_tui *t)
{
    og_prompt *p = &t->prompt;
    int y = t->rows - 1, x, width, start = 0, i, col;
    attr_t a = og_role_attr(t, R_INPUT);
    if (!p->active)
        return;
    if (t->message[0] && t->message_error && og_tui_ms_since(&t->message_time) < 8000)
        og_putf(t, y - 1, 0, t->cols, R_ERROR, 1, " %s", t->message);
    else if (p->hint[0] || p->preset_count) {
        char hint[200];
        snprintf(hint, sizeof hint, " %s", p->hint[0] ? p->hint : "up/down: presets");
        og_put(t, y - 1, 0, t->cols, R_DIM, 1, hint);
    }
    x = og_put(t, y, 0, t->cols / 2, R_HEADER, 0, p->label);
    x += og_put(t, y, x, 2, R_NORMAL, 0, ": ");
    width = t->cols - x - 1;
    if (width < 4)
        return;
    /* scroll so that the cursor shows */
    if (p->cursor >= width)
        start = p->cursor - width + 1;
    attron(a);
    move(y, x);
    for (i = start, col = 0; col < width; i++, col++) {
        if (i < p->len) {
            wchar_t w[2];
            w[0] = p->text[i];
            w[1] = 0;
            if (t->utf8 || w[0] < 0x80)
                addnwstr(w, 1);
            else
                addch('?');
        } else
            addch(' ');
    }
    attroff(a);
    move(y, x + p->cursor - start);
    curs_set(1);
}

/* ==== menu ================================================================================================ */

void og_menu_open(og_tui *t, const char *title, og_menu_select select)
{
    og_menu *m = &t->menu;
    memset(m, 0, sizeof *m);
    m->active = 1;
    snprintf(m->title, sizeof m->title, "%s", title);
    m->select = select;
    t->redraw = 1;
}

void og_menu_add(og_tui *t, const char *item, int hotkey, int value)
{
    og_menu *m = &t->menu;
    if (m->count >= OG_MENU_MAX)
        return;
    snprintf(m->items[m->count], sizeof m->items[0], "%s", item);
    m->hotkeys[m->count] = hotkey;
    m->values[m->count] = value;
    m->count++;
}

static int menu_pick(og_tui *t, int index)
{
    og_menu *m = &t->menu;
    og_menu_select select = m->select;
    if (index < 0 || index >= m->count)
        return OG_TUI_REDRAW;
    m->active = 0;
    m->selected = index;
    if (select)
        select(t, index);
    return OG_TUI_REDRAW;
}

int og_menu_key(og_tui *t, int key)
{
    og_menu *m = &t->menu;
    int i;
    for (i = 0; i < m->count; i++)
        if (m->hotkeys[i] && m->hotkeys[i] == key)
            return menu_pick(t, i);
    if (key == OG_KEY_ESC || key == 'q' || key == OG_CTRL('c') || key == OG_CTRL('g')) {
        m->active = 0;
        return OG_TUI_REDRAW;
    }
    if (key == OG_KFN(KEY_UP) || key == 'k') {
        if (m->selected > 0)
            m->selected--;
    } else if (key == OG_KFN(KEY_DOWN) || key == 'j') {
        if (m->selected < m->count - 1)
            m->selected++;
    } else if (key == OG_KFN(KEY_HOME) || key == 'g') {
        m->selected = 0;
    } else if (key == OG_KFN(KEY_END) || key == 'G') {
        m->selected = m->count - 1;
    } else if (key == OG_KFN(KEY_PPAGE)) {
        m->selected = m->selected > 10 ? m->selected - 10 : 0;
    } else if (key == OG_KFN(KEY_NPAGE)) {
        m->selected = m->selected + 10 < m->count ? m->selected + 10 : m->count - 1;
    } else if (key == '\r' || key == '\n' || key == OG_KFN(KEY_ENTER) || key == ' ') {
        return menu_pick(t, m->selected);
    } else if ((key >= 'A' && key <= 'Z') || (key >= '0' && key <= '9')) {
        /* to the next item starting with that letter (lower-case letters move and quit) */
        for (i = 1; i <= m->count; i++) {
            int k = (m->selected + i) % m->count;
            if (toupper((unsigned char)m->items[k][0]) == key) {
                m->selected = k;
                break;
            }
        }
    }
    return OG_TUI_REDRAW;
}

void og_menu_draw(og_tui *t)
{
    og_menu *m = &t->menu;
    int width = og_text_width(m->title) + 6, height, y, x, i, rows;
    if (!m->active)
        return;
    for (i = 0; i < m->count; i++) {
        int w = og_text_width(m->items[i]) + 8;
        if (w > width)
            width = w;
    }
    if (width > t->cols - 2)
        width = t->cols - 2;
    rows = m->count;
    if (rows > t->rows - 6)
        rows = t->rows - 6;
    height = rows + 2;
    y = (t->rows - height) / 2;
    x = (t->cols - width) / 2;
    if (m->selected < m->top)
        m->top = m->selected;
    if (m->selected >= m->top + rows)
        m->top = m->selected - rows + 1;
    for (i = 0; i < height; i++)
        og_put(t, y + i, x, width, R_MENU, 1, "");
    og_frame(t, y, x, height, width, R_MENU, m->title);
    for (i = 0; i < rows; i++) {
        int k = m->top + i;
        char line[128];
        if (m->hotkeys[k] > ' ' && m->hotkeys[k] < 127)
            snprintf(line, sizeof line, "%s %c  %s", k == m->selected ? ">" : " ", m->hotkeys[k], m->items[k]);
        else
            snprintf(line, sizeof line, "%s    %s", k == m->selected ? ">" : " ", m->items[k]);
        og_put(t, y + 1 + i, x + 1, width - 2, k == m->selected ? R_SELECT : R_MENU, 1, line);
    }
    if (m->top > 0)
        og_put(t, y, x + width - 4, 1, R_MENU, 0, "^");
    if (m->top + rows < m->count)
        og_put(t, y + height - 1, x + width - 4, 1, R_MENU, 0, "v");
}
