/* ogive: the command line. One table of subcommands; each lives in its own file. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include "commands.h"

typedef struct command {
    const char *name;
    int (*run)(int argc, char **argv);
    const char *help;
} command;

static const command commands[] = {
    { "info", og_cmd_info, "info FILE.ork|--example [--json]   the design tree, length, diameter, mass, CG, simulations" },
    { "convert", og_cmd_convert, "convert IN.ork OUT.ork [--container plain|gzip|zip] [--force] [--drop-decals]   load and save (round trip)" },
    { "motors", og_cmd_motors, "motors [--class C] [--manufacturer M] [--diameter MM] [--json]   the motor database" },
    { "motor", og_cmd_motor, "motor [--json] FILE|NAME   a motor's figures and thrust curve" },
    { "bench", og_cmd_bench, "bench FILE.ork [-n N | --seconds S] [--sim K] [--json] [--motors DIR]   flights per second" },
    { "sim", og_cmd_sim, "sim FILE.ork [--sim N|--all] [--csv OUT] [--seed S] [--json] [--motors DIR]   fly it" },
    { "dispersion", og_cmd_dispersion, "dispersion FILE.ork [--sim N] [-n 1000] [--seed S] [--threads T] [--json] [--csv OUT] [--kml OUT] [--svg OUT]\n"
                                       "      Monte Carlo: the spread of apogee, speeds and landing, ellipses, failed checks" },
    { "hil", og_cmd_hil, "hil FILE.ork (--device PATH | --pty [--exec CMD] | --in-process) [--realtime] ...   hardware in the loop" },
    { "aero", og_cmd_aero, "aero FILE.ork|--example [--mach M] [--aoa DEG] [--cg M] [--sweep mach A:B:STEP] [--json]\n"
                           "      CP, CG, stability, CNa and drag parts of the rocket and each component" },
    { "draw", og_cmd_draw, "draw FILE.ork [--config N] [--out rocket.svg] [--back]   the rocket to scale as SVG, CG, CP, dimensions" },
    { "template", og_cmd_template, "template FILE.ork [--out fins.svg] [--paper a4|letter]   fins, rings, marking guides at 1:1 (SVG)" },
    { "plot", og_cmd_plot, "plot FILE.ork --sim N [--y Q,Q] [--y2 Q] [--x Q] [--out flight.svg]   a flight's series as SVG" },
};

static int usage(FILE *out)
{
    size_t i;
    fprintf(out, "usage: ogive COMMAND [ARGS]\n\ncommands:\n");
    for (i = 0; i < sizeof commands / sizeof commands[0]; i++)
        fprintf(out, "  %s\n", commands[i].help);
    return out == stderr ? 2 : 0;
}

int main(int argc, char **argv)
{
    size_t i;
    if (argc < 2)
        return usage(stderr);
    if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h") || !strcmp(argv[1], "help"))
        return usage(stdout);
    for (i = 0; i < sizeof commands / sizeof commands[0]; i++)
        if (!strcmp(argv[1], commands[i].name)) {
            int status = commands[i].run(argc - 2, argv + 2);
            /* what was printed must have reached its file: a full disk or a closed pipe is a failure */
            if (fflush(stdout) != 0 || ferror(stdout)) {
                fprintf(stderr, "ogive %s: writing the output failed: %s\n", argv[1], strerror(errno));
                return status ? status : 1;
            }
            return status;
        }
    fprintf(stderr, "ogive: unknown command '%s'\n", argv[1]);
    return usage(stderr);
}
