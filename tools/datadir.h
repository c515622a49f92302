/* Where the files shipped with ogive are: motors/ and designs/, installed under <datadir>/ogive, or
 * the source tree's copies when the program runs from its build directory (or was never installed).
 * Shared by the command line (tools/) and the terminal UI (tui/); host only. */
#ifndef OGIVE_TOOLS_DATADIR_H
#define OGIVE_TOOLS_DATADIR_H

#include <stddef.h>

/* Writes the directory of the shipped `what` ("motors", "designs") to buf and returns 1, or returns 0
 * when neither the installed nor the source tree's copy exists. The build-directory case comes first:
 * a program run from the build tree reads the sources it was built from, not an older installed copy. */
int og_shipped_dir(const char *what, char *buf, size_t size);

#endif
