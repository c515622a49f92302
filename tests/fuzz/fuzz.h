/* The bodies of the fuzz targets, shared by their libFuzzer entry points (fuzz_*.c, built with
 * -Dfuzz=enabled) and by the regression test that replays every input they found (test_regress.c,
 * built always). */
#ifndef OG_FUZZ_H
#define OG_FUZZ_H

#include <stddef.h>
#include <stdint.h>

/* What a target does when one of its checks fails. The default prints the message and aborts, which
 * is what libFuzzer needs to keep the input; the regression test fails the cmocka test instead. */
typedef void (*og_fuzz_hook)(const char *message);
void og_fuzz_set_hook(og_fuzz_hook hook);
#if defined(__GNUC__)
__attribute__((format(printf, 1, 2)))
/* The libFuzzer entry points of a target whose body reads bytes that may be XML (the parser is set up
 * once, as libxml2 asks for threads): OG_FUZZ_XML_MAIN(og_fuzz_ork). The file expanding it includes
 * <libxml/parser.h>. */
#define OG_FUZZ_XML_MAIN(body)                                                                         \
    int LLVMFuzzerInitialize(int *argc, char ***argv);                                                 \
    int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);                                      \
    int LLVMFuzzerInitialize(int *argc, char ***argv)                                                  \
    {                                                                                                  \
        (void)argc;                                                                                    \
        (void)argv;                                                                                    \
        xmlInitParser();                                                                               \
        return 0;                                                                                      \
    }                                                                                                  \
    int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)                                       \
    {                                                                                                  \
        body(data, size);                                                                              \
        return 0;                                                                                      \
    }

#endif
void og_fuzz_finding(const char *fmt, ...);

/* Any bytes as a .ork file's content (tests/fuzz/fuzz_ork.c). */
void og_fuzz_ork(const uint8_t *data, size_t size);
/* Any bytes as a RockSim .rkt design, read, checked and converted to an .ork (tests/fuzz/fuzz_rkt.c). */
void og_fuzz_rkt(const uint8_t *data, size_t size);
/* Any bytes as a motor file (.eng, .rse) (tests/fuzz/fuzz_motorfile.c). */
void og_fuzz_motorfile(const uint8_t *data, size_t size);
/* Any bytes as the records of a motor database (.ogm), given a header that fits them
 * (tests/fuzz/fuzz_motordb.c). */
void og_fuzz_motordb(const uint8_t *data, size_t size);
/* Bytes as a program that builds a design through the API, then validates, compiles and flies it
 * (tests/fuzz/fuzz_design.c). strict: a valid design whose flight goes non-finite is a finding too. */
void og_fuzz_design(const uint8_t *data, size_t size, int strict);

/* The libFuzzer entry points of a target whose body reads bytes that may be XML (the parser is set up
 * once, as libxml2 asks for threads): OG_FUZZ_XML_MAIN(og_fuzz_ork). The file expanding it includes
 * <libxml/parser.h>. */
#define OG_FUZZ_XML_MAIN(body)                                                                         \
    int LLVMFuzzerInitialize(int *argc, char ***argv);                                                 \
    int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);                                      \
    int LLVMFuzzerInitialize(int *argc, char ***argv)                                                  \
    {                                                                                                  \
        (void)argc;                                                                                    \
        (void)argv;                                                                                    \
        xmlInitParser();                                                                               \
        return 0;                                                                                      \
    }                                                                                                  \
    int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)                                       \
    {                                                                                                  \
        body(data, size);                                                                              \
        return 0;                                                                                      \
    }

#endif
