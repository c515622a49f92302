/* Estes C6, class C, 8.82 N s: made by `ogive motor --c` from thrustcurve-2015/Estes_C6_1.eng.
 * A finished og_motor (ogive/motor.h): pass its address to og_model_compile. Needs OG_MAX_CURVE_POINTS
 * >= 25 and OG_MAX_MOTOR_DELAYS >= 4, and the og_real of the build that printed it (double) for the same
 * figures bit for bit. */
#if OG_MAX_CURVE_POINTS < 25 || OG_MAX_MOTOR_DELAYS < 4
#error "og_motor_estes_c6 needs OG_MAX_CURVE_POINTS >= 25 and OG_MAX_MOTOR_DELAYS >= 4"
#endif
static const og_motor og_motor_estes_c6 = {
    .manufacturer = "Estes",
    .designation = "C6",
    .type = OG_MOTOR_TYPE_SINGLE_USE,
    .diameter = 0.018,
    .length = 0.07,
    .delays = {0.0, 3.0, 5.0, 7.0},
    .delay_count = 4,
    .propellant_mass = 0.0108,
    .total_mass = 0.0231,
    .point_count = 25,
    .time = {0.0, 0.031, 0.092, 0.139, 0.192, 0.209, 0.231, 0.248,
        0.292, 0.37, 0.475, 0.671, 0.702, 0.723, 0.85, 1.063,
        1.211, 1.242, 1.303, 1.468, 1.656, 1.821, 1.834, 1.847,
        1.86},
    .thrust = {0.0, 0.946, 4.826, 9.936, 14.09, 11.446, 7.381, 6.151,
        5.489, 4.921, 4.448, 4.258, 4.542, 4.164, 4.448, 4.353,
        4.353, 4.069, 4.258, 4.353, 4.448, 4.448, 2.933, 1.325,
        0.0},
    .mass = {0.0108, 0.010782039681814192, 0.01056640562498143, 0.010141488479725739, 0.009361625080325607, 0.009095758966696827, 0.008842091366933728, 0.008701203982471609,
        0.008387538410554417, 0.007890252072134155, 0.007287770546740376, 0.006242723288177093, 0.006075650560867248, 0.005963681211735467, 0.0052938445123064636, 0.004145762743389712,
        0.00335664542569907, 0.0031967492314486706, 0.002885663855279852, 0.0020155046285469454, 0.001002174240958451, 0.00010321517917515864, 4.4450042065328254e-05, 1.0549221876510729e-05,
        0.0},
    .has_mass_curve = 0,
    .has_cg_curve = 0,
    .total_impulse = 8.817238000000001,
    .peak_thrust = 14.09,
    .digest = "c8743ef3fa99e14a89885cbe0ead47b2",
    .finished = 1,
};
