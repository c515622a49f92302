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
  'sim-adaptive.c',
  'warnings.c',
  'sensors.c',
  'motor.c',
  'dispersion.c',
)

# The core goes whole into the shared library (src/io), built position-independent: without
# -fno-semantic-interposition every call between its exported functions (sim.c to og_wind_at, the
# wind's og_rng_gaussian to og_rng_next) goes through the PLT and none is inlined, as if another
# library could replace them. No firmware build is position-independent, so its code does not change.
core_pic_args = meson.get_compiler('c').get_supported_arguments(['-fno-semantic-interposition'])

libogive_core = static_library('ogive-core', core_sources,
  include_directories: inc,
  c_args: core_warnings + core_float_args + core_pic_args + ['-DOG_BUILDING_LIBRARY'],
  dependencies: libm,
  gnu_symbol_visibility: 'hidden',
  install: true)

ogive_core_dep = declare_dependency(
  link_with: libogive_core,
  include_directories: inc,
  compile_args: ogive_args,
  dependencies: libm)
meson.override_dependency('ogive-core', ogive_core_dep)

# ogive-core.pc: the core alone, for firmware and its host-side tests: C99 and <math.h>, no heap, no
# libxml2. Installed in every build, a cross build for a board included.
pkg = import('pkgconfig')
pkg.generate(
  name: 'ogive-core',
  filebase: 'ogive-core',
  description: 'model-rocket flight simulation core: no heap, no stdio, no OS',
  libraries: [libogive_core, '-lm'],
  extra_cflags: real_args + pkg_config_args,
  variables: ['real=' + get_option('real')])
