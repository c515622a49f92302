/* The flight's recorded quantities (see quantities.h). */
#include <string.h>
#include "quantities.h"

#define Q(name, unit, field, or) { name, unit, offsetof(og_flight_data, field), or }

static const og_quantity quantities[] = {
    Q("Time", OG_U_TIME, time, "Time"),
    Q("Altitude", OG_U_DISTANCE, altitude, "Altitude"),
    Q("Vertical velocity", OG_U_VELOCITY, vertical_velocity, "Vertical velocity"),
    Q("Total velocity", OG_U_VELOCITY, total_velocity, "Total velocity"),
    Q("Vertical acceleration", OG_U_ACCEL, vertical_acceleration, "Vertical acceleration"),
    Q("Total acceleration", OG_U_ACCEL, total_acceleration, "Total acceleration"),
    Q("Position east", OG_U_DISTANCE, east, "Position East of launch"),
    Q("Position north", OG_U_DISTANCE, north, "Position North of launch"),
    Q("Lateral distance", OG_U_DISTANCE, lateral_distance, "Lateral distance"),
    Q("Angle of attack", OG_U_ANGLE, aoa, "Angle of attack"),
    Q("Roll rate", OG_U_RATE, roll_rate, "Roll rate"),
    Q("Pitch rate", OG_U_RATE, pitch_rate, "Pitch rate"),
    Q("Yaw rate", OG_U_RATE, yaw_rate, "Yaw rate"),
    Q("Mass", OG_U_MASS, mass, "Mass"),
    Q("Motor mass", OG_U_MASS, motor_mass, "Motor mass"),
    Q("CG location", OG_U_LENGTH, cg, "CG location"),
    Q("CP location", OG_U_LENGTH, cp, "CP location"),
    Q("Stability margin", OG_U_CALIBER, stability, "Stability margin calibers"),
    Q("Longitudinal inertia", OG_U_INERTIA, inertia_long, "Longitudinal moment of inertia"),
    Q("Rotational inertia", OG_U_INERTIA, inertia_rot, "Rotational moment of inertia"),
    Q("Thrust", OG_U_FORCE, thrust, "Thrust"),
    Q("Drag force", OG_U_FORCE, drag, "Drag force"),
    Q("Drag coefficient", OG_U_NONE, cd, "Drag coefficient"),
    Q("Friction drag coefficient", OG_U_NONE, cd_friction, "Friction drag coefficient"),
    Q("Pressure drag coefficient", OG_U_NONE, cd_pressure, "Pressure drag coefficient"),
    Q("Base drag coefficient", OG_U_NONE, cd_base, "Base drag coefficient"),
    Q("Normal force coefficient", OG_U_NONE, cn, "Normal force coefficient"),
    Q("Mach number", OG_U_NONE, mach, "Mach number"),
    Q("Reynolds number", OG_U_NONE, reynolds, "Reynolds number"),
    Q("Air density", OG_U_AIRDENSITY, air_density, "Air density"),
    Q("Air pressure", OG_U_PRESSURE, air_pressure, "Air pressure"),
    Q("Air temperature", OG_U_TEMPERATURE, air_temperature, "Air temperature"),
    Q("Speed of sound", OG_U_VELOCITY, speed_of_sound, "Speed of sound"),
    Q("Wind speed", OG_U_WIND, wind_speed, "Wind velocity"),
    Q("Time step", OG_U_TIME, time_step, "Simulation time step"),
    Q("Gravity", OG_U_ACCEL, gravity, "Gravitational acceleration"),
};

int og_quantity_count(void)
{
    return (int)(sizeof quantities / sizeof quantities[0]);
}

const og_quantity *og_quantity_get(int index)
{
    if (index < 0 || index >= og_quantity_count())
        return NULL;
    return &quantities[index];
}

int og_quantity_find(const char *name)
{
    int i;
    for (i = 0; i < og_quantity_count(); i++)
        if (!strcmp(quantities[i].name, name))
            return i;
    return -1;
}

double og_quantity_value(const og_quantity *q, const og_flight_data *d)
{
    og_real v;
    memcpy(&v, (const char *)d + q->offset, sizeof v);
    return (double)v;
}
