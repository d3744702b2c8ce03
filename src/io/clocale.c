/* The C numeric locale for the readers and writers (clocale.h). */
#define _POSIX_C_SOURCE 200809L
#include <locale.h>
#include "clocale.h"

void wisei_c_numbers_open(wisei_c_numbers *s)
{
    s->c = (void *)newlocale(LC_NUMERIC_MASK, "C", (locale_t)0);
    s->prev = NULL;
}

void wisei_c_numbers_enter(wisei_c_numbers *s)
{
    if (s->c) s->prev = (void *)uselocale((locale_t)s->c);
}

void wisei_c_numbers_leave(wisei_c_numbers *s)
{
    if (s->c && s->prev) uselocale((locale_t)s->prev);
    s->prev = NULL;
}

void wisei_c_numbers_close(wisei_c_numbers *s)
{
    if (s->c) freelocale((locale_t)s->c);
    s->c = s->prev = NULL;
}

void wisei_c_numbers_begin(wisei_c_numbers *s)
{
    wisei_c_numbers_open(s);
    wisei_c_numbers_enter(s);
}

void wisei_c_numbers_end(wisei_c_numbers *s)
{
    wisei_c_numbers_leave(s);
    wisei_c_numbers_close(s);
}
