# The `ogive` command line. Each subcommand lives in its own file and is listed in tools/ogive.c.
ogive_cli_sources = files(
  'ogive.c',
  'cmd_info.c',
  'cmd_aero.c',
)
if io_enabled
  ogive_cli = executable('ogive', ogive_cli_sources,
    dependencies: [ogive_dep],
    c_args: ['-D_POSIX_C_SOURCE=200809L'],
    install: true)
endif

if io_enabled
  test('ogive-info', ogive_cli, args: ['info', '--example'], suite: 'tools')
  test('ogive-aero', ogive_cli, args: ['aero', '--example', '--mach', '0.5', '--aoa', '2'], suite: 'tools')
  test('ogive-aero-json', ogive_cli, args: ['aero', '--example', '--json'], suite: 'tools')
  test('ogive-aero-sweep', ogive_cli, args: ['aero', '--example', '--sweep', 'mach', '0:2:0.1', '--json'],
       suite: 'tools')
  test('ogive-aero-bad-option', ogive_cli, args: ['aero', '--example', '--mach', 'fast'], suite: 'tools',
       should_fail: true)
endif
