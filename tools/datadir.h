/* Where the files shipped with ogive are: motors/ and designs/, installed under <datadir>/ogive, or
 * the source tree's copies when the program runs from its build directory. Shared by the command line
 * (tools/) and the terminal UI (tui/); host only (Linux's /proc/self/exe for the build-tree case).
 *
 * The lookup, first match wins (docs/cli.md, "Where the shipped files are"):
 *   1. $OGIVE_DATADIR/<what> when OGIVE_DATADIR is set and not empty; then nothing else is tried.
 *   2. Run from a build directory: the file "ogive-datadir" beside the program (Meson writes it into
 *      the build tree's tools/ and tui/; it is never installed) names the source tree, so
 *      <source tree>/<what>; then nothing else is tried. A program run from the build tree reads the
 *      sources it was built from, not an older installed copy.
 *   3. Installed: <prefix>/<datadir>/ogive/<what> (Meson's prefix and datadir options). */
#ifndef OGIVE_TOOLS_DATADIR_H
#define OGIVE_TOOLS_DATADIR_H

#include <stddef.h>

/* Writes the directory of the shipped `what` ("motors", "designs") to buf (size bytes) and returns 1,
 * or writes "" and returns 0 when the lookup above finds no such directory. */
int og_shipped_dir(const char *what, char *buf, size_t size);

#endif
