/* The terminal and its signals (see terminal.h).
 *
 * The only file-scope state of the program lives here: a signal handler can reach nothing else. It is
 * the flag the handlers set, the terminal modes to restore, and the escape sequences that take the
 * terminal out of curses' mode, copied at start so that the crash handler needs no library call but
 * tcsetattr and write (both async-signal-safe). */
#include <curses.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <termios.h>
#include <unistd.h>
#include "draw.h"
#include "terminal.h"
/* last: <term.h> defines macros (lines, columns ...) that would clash with the headers above */
#include <term.h>

static volatile sig_atomic_t signal_flag;
static volatile sig_atomic_t term_active;
static struct termios saved_modes;
static int have_saved_modes;
static char restore_seq[256];
static size_t restore_len;
static const int crash_signals[] = { SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT };
static struct sigaction old_crash[sizeof crash_signals / sizeof crash_signals[0]];
static struct sigaction old_int, old_term, old_hup;

static void on_quit_signal(int sig)
{
    signal_flag = sig == SIGINT ? 1 : 2;
}

static void restore_terminal_now(void)
{
    if (!term_active)
        return;
    term_active = 0;
    if (restore_len) {
        ssize_t w = write(STDOUT_FILENO, restore_seq, restore_len);
        (void)w;
    }
    if (have_saved_modes)
        tcsetattr(STDIN_FILENO, TCSANOW, &saved_modes);
}

static void on_crash(int sig, siginfo_t *info, void *context)
{
    size_t i;
    restore_terminal_now();
    for (i = 0; i < sizeof crash_signals / sizeof crash_signals[0]; i++)
        if (crash_signals[i] == sig) {
            /* hand over to whoever had the signal before (a sanitizer's report), else the default */
            if (old_crash[i].sa_flags & SA_SIGINFO) {
                if (old_crash[i].sa_sigaction) {
                    sigaction(sig, &old_crash[i], NULL);
                    old_crash[i].sa_sigaction(sig, info, context);
                    return;
                }
            } else if (old_crash[i].sa_handler != SIG_DFL && old_crash[i].sa_handler != SIG_IGN &&
                       old_crash[i].sa_handler != NULL) {
                sigaction(sig, &old_crash[i], NULL);
                old_crash[i].sa_handler(sig);
                return;
            }
        }
    signal(sig, SIG_DFL);
    raise(sig);
}

static void add_seq(const char *cap)
{
    char *s = tigetstr(cap);
    size_t n;
    if (!s || s == (char *)-1)
        return;
    n = strlen(s);
    if (restore_len + n < sizeof restore_seq) {
        memcpy(restore_seq + restore_len, s, n);
        restore_len += n;
    }
}

int og_term_start(og_tui *t, int mono)
{
    struct sigaction sa;
    size_t i;
    if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
        return -1;
    have_saved_modes = tcgetattr(STDIN_FILENO, &saved_modes) == 0;
    if (!initscr())
        return -1;
    term_active = 1;
    raw();
    noecho();
    nonl();
    keypad(stdscr, TRUE);
    nodelay(stdscr, TRUE);
    set_escdelay(25);
    curs_set(0);
    t->colour = !mono && has_colors() && !getenv("NO_COLOR");
    if (t->colour) {
        start_color();
        use_default_colors();
    }
    og_roles_init(t);
    restore_len = 0;
    add_seq("sgr0");
    add_seq("cnorm");
    add_seq("rmcup");
    add_seq("rmkx");

    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_quit_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
    sigaction(SIGHUP, &sa, &old_hup);
    memset(&sa, 0, sizeof sa);
    sa.sa_sigaction = on_crash;
    sa.sa_flags = SA_SIGINFO | SA_RESETHAND;
    sigemptyset(&sa.sa_mask);
    for (i = 0; i < sizeof crash_signals / sizeof crash_signals[0]; i++)
        sigaction(crash_signals[i], &sa, &old_crash[i]);
    getmaxyx(stdscr, t->rows, t->cols);
    return 0;
}

void og_term_stop(og_tui *t)
{
    size_t i;
    (void)t;
    if (!term_active)
        return;
    term_active = 0;
    curs_set(1);
    endwin();
    for (i = 0; i < sizeof crash_signals / sizeof crash_signals[0]; i++)
        sigaction(crash_signals[i], &old_crash[i], NULL);
    sigaction(SIGINT, &old_int, NULL);
    sigaction(SIGTERM, &old_term, NULL);
    sigaction(SIGHUP, &old_hup, NULL);
}

int og_term_signal(void)
{
    int s = signal_flag;
    signal_flag = 0;
    return s;
}
