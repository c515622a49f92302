/* The warnings met reading a design, as each command shows them. */
#include <stdio.h>
#include "args.h"
#include "commands.h"

void og_tool_load_warnings(const og_ork *ork)
{
    int i;
    for (i = 0; ork && i < og_ork_warning_count(ork); i++)
        fprintf(stderr, "ogive %s: warning: %s\n", og_args_command(), og_ork_warning(ork, i));
}

void og_tool_json_load_warnings(og_json *j, const char *key, const og_ork *ork)
{
    int i;
    og_json_array(j, key);
    for (i = 0; ork && i < og_ork_warning_count(ork); i++)
        og_json_string(j, NULL, og_ork_warning(ork, i));
    og_json_end(j);
}
