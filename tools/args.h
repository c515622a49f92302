/* The command line's argument reading: options through getopt_long, and one strict reader for every
 * number an option or operand takes. A value that is not wholly a number, or is out of its range, is
 * a usage error that names the option and the range (the caller returns OG_USAGE, exit status 2). */
#ifndef OGIVE_TOOLS_ARGS_H
#define OGIVE_TOOLS_ARGS_H

#include <getopt.h>
#include "ogive/sim.h"

#define OG_USAGE 2 /* the exit status of a usage error */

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
/* --integrator adaptive|rk4 (docs/integrator.md): *out NULL for rk4; 0 (and the message) when
 * neither */
int og_args_integrator(const char *text, const og_integrator **out);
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
