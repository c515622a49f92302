/* The man pages of the command line, written from the same og_command tables (args.h) as --help:
 * ogive.1 (every command, one entry each) and ogive-CMD.1 for each command ("motors add":
 * ogive-motors-add.1), its synopsis, description and every option. `ogive --man DIR` calls it; the
 * build does (docs/meson.build, tools/make-man.py). */
#ifndef OGIVE_TOOLS_MAN_H
#define OGIVE_TOOLS_MAN_H

#include "args.h"

/* Writes the pages into the directory dir. Returns 0, or 1 after naming a file it could not write. */
int og_man_write(const og_command *const *commands, int count, const char *dir);

#endif
