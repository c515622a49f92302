/* The subcommands of the `ogive` command line. Each takes argc/argv after the command name and
 * returns the process exit status (0 ok, 1 failure, 2 usage). */
#ifndef OGIVE_TOOLS_COMMANDS_H
#define OGIVE_TOOLS_COMMANDS_H

int og_cmd_info(int argc, char **argv);
int og_cmd_convert(int argc, char **argv);
int og_cmd_aero(int argc, char **argv);

#endif
