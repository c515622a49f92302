public_headers = files(
  'config.h',
  'types.h',
  'component.h',
  'geometry.h',
  'mass.h',
  'aero.h',
  'example.h',
  'ogive.h',
  'io.h',
)
install_headers(public_headers, subdir: 'ogive')
