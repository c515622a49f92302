# The `ogive` command line. Each subcommand lives in its own file and is listed in tools/ogive.c.
ogive_cli_sources = files(
  'ogive.c',
  'cmd_info.c',
)
if io_enabled
  ogive_cli = executable('ogive', ogive_cli_sources,
    dependencies: [ogive_dep],
    c_args: ['-D_POSIX_C_SOURCE=200809L'],
    install: true)
endif

if io_enabled
  test('ogive-info', ogive_cli, args: ['info', '--example'], suite: 'tools')
endif
