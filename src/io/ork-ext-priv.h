/* Internals of the extensions of a .ork simulation (ork-ext.c), shared with the flight runner
 * (ext-flight.c). */
#ifndef OGIVE_ORK_EXT_PRIV_H
#define OGIVE_ORK_EXT_PRIV_H

#include <libxml/tree.h>
#include "ogive/ext.h"

/* The attribute ogive writes on an extension switched off in ogive (OpenRocket reads no such
 * attribute and ignores it). */
#define OG_EXT_OFF_ATTR "ogive-enabled"

typedef struct og_ork_ext_item {
    og_ext ext;              /* what the API hands out */
    char *id;
    og_ext_entry *entries;
    char **keys, **texts;
    xmlNodePtr node;         /* the <extension> or <listener> element */
} og_ork_ext_item;

typedef struct og_ork_ext_sim {
    int loaded;
    int count;
    og_ork_ext_item *items;
} og_ork_ext_sim;

typedef struct og_ork_ext_store {
    int sim_count;
    og_ork_ext_sim *sims;
} og_ork_ext_store;

/* Frees what the document's extensions hold (og_ork_free calls it). */
void og_ork_ext_free(og_ork *ork);

/* The getters of OpenRocket's extension configuration (openrocket-extensions.md 1.1): a number key
 * reads any number entry (og_ext_number: 1 and *v, or 0 when missing or of another type); an integer
 * key truncates toward zero; a string key reads only a string entry, a boolean key only a boolean one;
 * an entry of another type counts as missing (the fallback). */
int og_ext_number(const og_ext *x, const char *key, double *v);
double og_ext_real(const og_ext *x, const char *key, double fallback);
long og_ext_integer(const og_ext *x, const char *key, long fallback);
const char *og_ext_string(const og_ext *x, const char *key, const char *fallback);
int og_ext_boolean(const og_ext *x, const char *key, int fallback);

/* 1 for the 15.03-22.02 air start id (...extension.impl.AirStart, defaults 0 and 0), which OpenRocket
 * 24 no longer finds. */
int og_ext_id_is_old_air_start(const char *id);

#endif
