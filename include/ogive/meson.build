public_headers = files(
  'config.h',
  'types.h',
  'component.h',
  'geometry.h',
  'mass.h',
  'example.h',
  'launch.h',
  'atmosphere.h',
  'wind.h',
  'ogive.h',
  'io.h',
  'ork.h',
  'motor.h',
  'motorfile.h',
  'motordb.h',
)
install_headers(public_headers, subdir: 'ogive')
