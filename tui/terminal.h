/* ogive-tui: the terminal: curses set up and torn down, and the signals that must never leave the
 * terminal broken (Ctrl-C, SIGTERM, SIGHUP end the program cleanly; a crash restores the terminal
 * before the default action, or the sanitizer's handler, runs). */
#ifndef OGIVE_TUI_TERMINAL_H
#define OGIVE_TUI_TERMINAL_H

#include "tui.h"

/* Starts curses on the terminal: raw keys (Ctrl-C, Ctrl-S, Ctrl-Z reach the program), no echo, keypad,
 * colours unless mono (or NO_COLOR is set, or the terminal has none). Returns 0, -1 when there is no
 * terminal. */
int og_term_start(og_tui *t, int mono);
/* Restores the terminal. Safe to call twice. */
void og_term_stop(og_tui *t);

/* Set by the signal handlers, read and cleared by the loop: 1 Ctrl-C / SIGINT (quit, asking about
 * unsaved changes), 2 SIGTERM / SIGHUP (quit now). */
int og_term_signal(void);

#endif
