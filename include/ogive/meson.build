public_headers = files(
  'config.h',
  'types.h',
  'component.h',
  'geometry.h',
  'mass.h',
  'example.h',
  'motor.h',
  'ogive.h',
  'io.h',
  'motorfile.h',
  'motordb.h',
)
install_headers(public_headers, subdir: 'ogive')
