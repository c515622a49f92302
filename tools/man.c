/* The man pages, written from the commands' own tables (args.h): see man.h. */
#include <errno.h>
#include <stdio.h>
#include <string.h>
#include "man.h"

#ifndef OG_VERSION
#define OG_VERSION "0.1.0"
#endif
#ifndef OG_MAN_DATE
#define OG_MAN_DATE "2026-12-23"
#endif

/* Text as roff: backslashes and hyphens escaped, a line that would start with a dot or a quote
 * guarded, a \n of the help's text a new line. */
static void put_text(FILE *f, const char *s)
{
    int line_start = 1;
    for (; *s; s++) {
        if (line_start && (*s == '.' || *s == '\''))
            fputs("\\&", f);
        line_start = 0;
        if (*s == '\\')
            fputs("\\e", f);
        else if (*s == '-')
            fputs("\\-", f);
        else if (*s == '\n') {
            fputs("\n.br\n", f);
            line_start = 1;
        } else
            fputc(*s, f);
    }
}

/* The page's file name for a command: "sim" -> ogive-sim, "motors add" -> ogive-motors-add. */
static void page_name(char *buf, size_t size, const char *command)
{
    size_t i;
    snprintf(buf, size, "ogive-%s", command);
    for (i = 0; buf[i]; i++)
        if (buf[i] == ' ')
            buf[i] = '-';
}

static void put_header(FILE *f, const char *name, const char *summary)
{
    char upper[64];
    size_t i;
    for (i = 0; name[i] && i + 1 < sizeof upper; i++)
        upper[i] = (char)(name[i] >= 'a' && name[i] <= 'z' ? name[i] - 'a' + 'A' : name[i]);
    upper[i] = '\0';
    fprintf(f, ".\\\" written by `ogive --man` from the commands' option tables (tools/args.h); do not edit\n");
    fprintf(f, ".TH %s 1 \"%s\" \"ogive %s\" \"ogive manual\"\n.SH NAME\n", upper, OG_MAN_DATE, OG_VERSION);
    put_text(f, name);
    fputs(" \\- ", f);
    put_text(f, summary);
    fputc('\n', f);
}

static void put_environment(FILE *f)
{
    fputs(".SH ENVIRONMENT\n"
          ".TP\n\\fBOGIVE_DATADIR\\fR\nthe directory of the shipped motors/ and designs/ in place of the installed one\n"
          ".TP\n\\fBOGIVE_MOTORS\\fR\nmore motor directories, colon\\-separated\n"
          ".TP\n\\fB~/.local/share/ogive/motors\\fR\nthe user's motor files (\\fBogive motors add\\fR)\n", f);
}

static int close_page(FILE *f, const char *path)
{
    if (ferror(f) | fclose(f)) {
        fprintf(stderr, "ogive --man: %s: %s\n", path, strerror(errno));
        return 1;
    }
    return 0;
}

static int command_page(const og_command *c, const char *dir)
{
    char name[64], path[4096];
    const og_option *o;
    FILE *f;
    page_name(name, sizeof name, c->name);
    snprintf(path, sizeof path, "%s/%s.1", dir, name);
    if (!(f = fopen(path, "w"))) {
        fprintf(stderr, "ogive --man: %s: %s\n", path, strerror(errno));
        return 1;
    }
    put_header(f, name, c->summary);
    fputs(".SH SYNOPSIS\n\\fBogive ", f);
    put_text(f, c->name);
    fputs("\\fR ", f);
    put_text(f, c->operands);
    fputs(" [\\fIoptions\\fR]\n.SH DESCRIPTION\n", f);
    put_text(f, c->description && c->description[0] ? c->description : c->summary);
    fputs("\n.SH OPTIONS\n", f);
    for (o = c->options; o && o->name; o++) {
        fputs(".TP\n", f);
        if (o->letter)
            fprintf(f, "\\fB\\-%c\\fR, ", o->letter);
        fputs("\\fB\\-\\-", f);
        put_text(f, o->name);
        fputs("\\fR", f);
        if (o->value) {
            fputs(" \\fI", f);
            put_text(f, o->value);
            fputs("\\fR", f);
        }
        fputc('\n', f);
        put_text(f, o->help);
        fputc('\n', f);
    }
    fputs(".TP\n\\fB\\-h\\fR, \\fB\\-\\-help\\fR\nthis help\n", f);
    put_environment(f);
    fputs(".SH SEE ALSO\n\\fBogive\\fR(1)\n", f);
    return close_page(f, path);
}

int og_man_write(const og_command *const *commands, int count, const char *dir)
{
    char path[4096], name[64];
    FILE *f;
    int i, status = 0;
    snprintf(path, sizeof path, "%s/ogive.1", dir);
    if (!(f = fopen(path, "w"))) {
        fprintf(stderr, "ogive --man: %s: %s\n", path, strerror(errno));
        return 1;
    }
    put_header(f, "ogive", "model\\-rocket design and flight simulation");
    fputs(".SH SYNOPSIS\n\\fBogive\\fR \\fICOMMAND\\fR [\\fIARGS\\fR]\n"
          ".SH DESCRIPTION\nThe command line of ogive: it reads OpenRocket and RockSim designs, flies their "
          "simulations and compares them with OpenRocket's results. Each command has its page; "
          "\\fBogive \\fICOMMAND\\fB \\-\\-help\\fR prints the same options.\n.SH COMMANDS\n", f);
    for (i = 0; i < count; i++) {
        page_name(name, sizeof name, commands[i]->name);
        fputs(".TP\n\\fBogive ", f);
        put_text(f, commands[i]->name);
        fputs("\\fR ", f);
        put_text(f, commands[i]->operands);
        fputc('\n', f);
        put_text(f, commands[i]->summary);
        fputs(" (", f);
        fprintf(f, "\\fB%s\\fR(1))\n", name);
    }
    put_environment(f);
    fputs(".SH SEE ALSO\n", f);
    for (i = 0; i < count; i++) {
        page_name(name, sizeof name, commands[i]->name);
        fprintf(f, "\\fB%s\\fR(1), ", name);
    }
    fputs("\\fBogive\\-tui\\fR(1)\n", f);
    status |= close_page(f, path);
    for (i = 0; i < count; i++)
        status |= command_page(commands[i], dir);
    return status;
}
