/* ogive host layer: what a flight needs around the core: finding a configuration's motors in the
 * motor database, recording the full time series, and writing it as CSV. */
#ifndef OGIVE_FLIGHT_H
#define OGIVE_FLIGHT_H

#include <stddef.h>
#include "ogive/motordb.h"
#include "ogive/sim.h"
#include "ogive/ork.h"

#ifdef __cplusplus
extern "C" {
#endif

/* Finds the motor of every slot of configuration `config`: by digest when the design stores one and
 * the database has it, else by manufacturer and designation (noted in `note`, which may be NULL).
 * motors[i] is for rocket->configs[config].slots[i]. OG_ERR_NOT_FOUND names a motor that is not in
 * the database. */
OG_EXPORT OG_CHECK_RESULT og_status og_motordb_resolve(const og_motordb *db, const og_rocket *rocket, int config,
                                                       const og_motor *motors[OG_MAX_MOUNTS], char *note,
                                                       size_t note_size, og_error *err);

/* The compiled model of simulation `sim` of a loaded .ork: its configuration's motors found in db
 * (og_motordb_resolve; `note` as there), then og_model_compile. OG_ERR_NOT_FOUND when the simulation
 * names no known configuration or a motor is missing (the flight can be skipped); any other status is
 * the compiler's. The database must outlive the model (the model points at its motors). */
OG_EXPORT OG_CHECK_RESULT og_status og_ork_sim_model(og_ork *ork, int sim, const og_motordb *db, og_model *model,
                                                     char *note, size_t note_size, og_error *err);

/* The outcome's key ("flew", "no_motor", "no_liftoff", "rod_not_cleared", "not_landed", "failed",
 * "underway"), as the command line's JSON writes it. */
OG_EXPORT const char *og_flight_outcome_str(og_flight_outcome outcome);

/* Why a flight that ended other than OG_FLIGHT_FLEW did, in a sentence with its figures (the motors'
 * peak thrust against the weight, the guide's length, the time limit ...), written to buf; returns
 * buf. For OG_FLIGHT_FLEW it writes "flew". */
OG_EXPORT char *og_flight_outcome_explain(const og_sim *sim, char *buf, size_t size);

/* A warning in words, with its figure, its limit and the component's name ("recovery device deployed
 * at high speed: 'Main' at 24.3 m/s (limit 20 m/s)"), written to buf; returns buf. `rocket` names the
 * component (may be NULL). docs/warnings.md defines each. */
OG_EXPORT char *og_warning_describe(const og_warning *w, const og_rocket *rocket, char *buf, size_t size);

/* A growable record of every step of a flight. */
typedef struct og_recorder {
    og_flight_data *rows;
    size_t count;
    size_t capacity;
    int failed;    /* memory ran out: rows stop there */
} og_recorder;

/* A listener step callback that appends sim->data to the og_recorder given as user. */
OG_EXPORT int og_recorder_step(void *user, const og_sim *sim);
OG_EXPORT void og_recorder_free(og_recorder *rec);

/* Writes the rows as CSV with a header of quantity names and units (OpenRocket's names where they
 * exist: "Time (s)", "Altitude (m)", ...), atomically. */
OG_EXPORT OG_CHECK_RESULT og_status og_recorder_write_csv(const og_recorder *rec, const char *path, og_error *err);
/* The same with `extra` columns appended: column j called names[j], its value in row i
 * values[i * stride + j] (rows of them; blank past that or where not finite). */
OG_EXPORT OG_CHECK_RESULT og_status og_recorder_write_csv_columns(const og_recorder *rec, const char *path, int extra,
                                                                  const char *const *names, const double *values,
                                                                  size_t stride, size_t rows, og_error *err);

#ifdef __cplusplus
}
#endif

#endif
