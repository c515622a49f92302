# The built-in controllers (air start, roll control, stop): written on ogive/sim.h's public listener API
# alone, they are a library of their own beside the core, which a firmware links without the host layer
# (the cross build makes it for the Cortex-M4F; tools/build-mcu.sh prints its flash). The host layer's
# ogive/ext.h flies them for a .ork simulation's extensions, and the shared library holds them whole.
ext_sources = files('control.c')

libogive_ext = static_library('ogive-ext', ext_sources,
  include_directories: inc,
  c_args: core_warnings + core_float_args + core_pic_args + ['-DOG_BUILDING_LIBRARY'],
  dependencies: libm,
  gnu_symbol_visibility: 'hidden',
  install: not is_cross)

ogive_ext_dep = declare_dependency(
  link_with: [libogive_ext, libogive_core],
  include_directories: inc,
  compile_args: ogive_args,
  dependencies: libm)
meson.override_dependency('ogive-ext', ogive_ext_dep)
