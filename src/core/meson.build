core_sources = files(
  'status.c',
  'pool.c',
  'schema.c',
  'schema-labels.c',
  'component.c',
  'geometry.c',
  'validate.c',
  'mass.c',
  'aero.c',
  'aero-drag.c',
  'aero-forces.c',
  'aero-tables.c',
  'example.c',
  'launch.c',
  'atmosphere.c',
  'wind.c',
  'model.c',
  'pods.c',
  'sim.c',
  'sensors.c',
  'motor.c',
)

libogive_core = static_library('ogive-core', core_sources,
  include_directories: inc,
  c_args: core_warnings + core_float_args + ['-DOG_BUILDING_LIBRARY'],
  dependencies: libm,
  gnu_symbol_visibility: 'hidden',
  install: not is_cross)

ogive_core_dep = declare_dependency(
  link_with: libogive_core,
  include_directories: inc,
  compile_args: ogive_args,
  dependencies: libm)
meson.override_dependency('ogive-core', ogive_core_dep)
