public_headers = files(
  'config.h',
  'abi.h',
  'types.h',
  'component.h',
  'schema.h',
  'geometry.h',
  'mass.h',
  'aero.h',
  'example.h',
  'launch.h',
  'atmosphere.h',
  'wind.h',
  'sim.h',
  'ogive.h',
  'io.h',
  'ork.h',
  'motor.h',
  'motorfile.h',
  'motordb.h',
  'flight.h',
  'control.h',
  'ext.h',
  'fly.h',
  'dispersion.h',
  'disprun.h',
)
install_headers(public_headers, subdir: 'ogive')
# the limits chosen with -Dconfig, installed beside config.h; the pkg-config file passes them
# (-DOG_CONFIG=${includedir}/ogive/config-board.h) to whatever compiles against the library
pkg_config_args = []
if config_header != ''
  install_data(config_header, rename: 'config-board.h', install_dir: get_option('includedir') / 'ogive')
  pkg_config_args = ['-DOG_CONFIG=${includedir}/ogive/config-board.h']
endif
