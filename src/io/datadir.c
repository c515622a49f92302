/* Where the data installed with ogive is (ogive/io.h, og_data_dir). OG_DATA_DIR, the install prefix's
 * <datadir>/ogive, comes from Meson (src/io/meson.build); no path of the source or the build tree is
 * compiled in, so two builds of the same sources give the same bytes. */
#include <stdlib.h>
#include "ogive/io.h"

#ifndef OG_DATA_DIR
#define OG_DATA_DIR "/usr/local/share/ogive"
#endif

const char *og_data_dir(void)
{
    const char *env = getenv("OGIVE_DATADIR");
    return env && env[0] ? env : OG_DATA_DIR;
}
