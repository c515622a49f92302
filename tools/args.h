/* The command line's argument reading: options through getopt_long, and one strict reader for every
 * number an option or operand takes. A value that is not wholly a number, or is out of its range, is
 * a usage error that names the option and the range (the caller returns OG_USAGE, exit status 2). */
#ifndef OGIVE_TOOLS_ARGS_H
#define OGIVE_TOOLS_ARGS_H

#include <getopt.h>
#include <stdio.h>

#define OG_USAGE 2 /* the exit status of a usage error */

/* ==== a command: its option table, read by the parser and by the help ==========================
 *
 * Each command describes itself once, in an og_command in its own cmd_*.c: its name, its operands,
 * a line for `ogive --help`, a paragraph for `ogive CMD --help`, and a table of og_option rows. The
 * parser (og_args_start, og_args_option) builds getopt_long's tables from that table, and both help
 * texts are printed from it, so that what is parsed and what the help says cannot drift apart;
 * tests/cli_options_test.py also holds docs/cli.md's section of each command to the table.
 *
 * To add an option to a command, add one row to its table, e.g.
 *     { "units", 0, "SYSTEM", "metric (the default) or imperial", OPT_UNITS },
 * handle OPT_UNITS in the command's option function (the switch on what og_args_option returns), and
 * name `--units` in the command's section of docs/cli.md. A row with a short form (`-n`) has the letter
 * as its key; other keys are anything else that is not '?', ':' or -1 (an enum from 256 up, or a
 * letter no row uses as its short form). --help (-h) is every command's own: og_args_option returns
 * OG_ARGS_HELP for it, and the command answers with og_args_help(cmd, stdout).
 *
 * To add a command: an og_command (with its table and run function) in its cmd_*.c, declared in
 * commands.h, listed in tools/ogive.c's table; its section in docs/cli.md is headed "## ogive NAME". */
typedef struct og_option {
    const char *name;      /* the long form, without its dashes ("seed"); NULL ends the table */
    char letter;           /* the short form ('n' for -n), or 0 */
    const char *value;     /* the value's placeholder in the help ("S", "OUT.csv"); NULL: a flag */
    const char *help;      /* what it does, in words (the help fills them into its lines) */
    int key;               /* what og_args_option returns for it */
} og_option;

typedef struct og_command {
    const char *name;        /* "sim" */
    const char *operands;    /* "FILE.ork|FILE.rkt" (what follows the name in the usage line) */
    const char *summary;     /* one line for `ogive --help` */
    const char *description; /* what `ogive CMD --help` says before the options, in words */
    const og_option *options;
    int (*run)(int argc, char **argv);
} og_command;

#define OG_ARGS_HELP (-2)   /* og_args_option: --help or -h was given */

/* Starts parsing the options of `command` (argv: what follows its name, as og_args_begin). */
void og_args_start(const og_command *command, int argc, char **argv);
/* The next option's key (its value in og_args_value()), OG_ARGS_HELP, '?' after printing what is
 * wrong (an unknown option, a missing value), or -1 when the options are done. */
int og_args_option(void);
/* The option just returned, as the user would write it ("--seed", "-n"): for messages. */
const char *og_args_option_name(void);
/* `ogive CMD --help`: the usage line, the description, then each option with its help. Returns the
 * exit status of a help asked for (0, out stdout) or of a usage error (2, out stderr). */
int og_args_help(const og_command *command, FILE *out);
/* `ogive --help`: each command's name, operands and summary. The same exit statuses. */
int og_args_help_all(const og_command *const *commands, int count, FILE *out);

/* Starts option parsing of a subcommand: argv holds what follows the command name (argv[-1] is the
 * name, as main passed it). Then og_args_next until it returns -1; the operands are then
 * og_args_rest(). Unknown options and missing values are reported as "ogive CMD: ..." on stderr
 * and returned as '?'. */
void og_args_begin(const char *command, int argc, char **argv);
int og_args_next(const char *shortopts, const struct option *longopts);
/* The operands left (options may come before or after them), and how many. */
char **og_args_rest(int *count);
/* The one design a command takes after its options: sets *file to the operand and returns 1. With
 * `example` >= 0 the command also takes --example (example 1: it was given, *file is NULL). Prints
 * the usage error and returns 0 for two designs, for --example beside a file, and (without a message
 * of its own) for none. */
int og_args_design(int example, const char **file);
/* The value of the option just returned. */
const char *og_args_value(void);

/* Strict numbers: the whole of `text` (no blank, no sign where min >= 0 ... leading '+' allowed),
 * in [min, max]. On failure prints "ogive CMD: OPTION 'TEXT' is not a whole number from MIN to MAX"
 * and returns 0. */
int og_args_long(const char *option, const char *text, long min, long max, long *out);
/* A finite real number in [min, max] (decimal or exponent form; no nan, inf or hex). */
int og_args_real(const char *option, const char *text, double min, double max, double *out);
/* --drag spec|openrocket: sets *out to OG_DRAG_SPEC or OG_DRAG_OPENROCKET (ogive/aero.h); prints
 * "ogive CMD: --drag takes spec or openrocket, not 'TEXT'" and returns 0 for anything else. */
int og_args_drag(const char *text, int *out);
/* The name of a drag model, as --drag takes it ("spec", "openrocket"). */
const char *og_args_drag_name(int drag_model);
/* A usage error about an option's value: prints "ogive CMD: MESSAGE" and returns OG_USAGE. */
int og_args_error(const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 1, 2)))
#endif
    ;
/* The subcommand's name, for messages; og_args_name sets it for a command that runs getopt itself. */
const char *og_args_command(void);
void og_args_name(const char *command);

#endif
