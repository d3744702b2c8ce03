/* Numbers read and written in the C locale whatever the host program set: a host that calls
 * setlocale(LC_ALL, "") in a comma-decimal country must not break the CSV and scenario files.
 * The switch is the calling thread's own (POSIX uselocale), so other threads are untouched. */
#ifndef WISE_IO_CLOCALE_H
#define WISE_IO_CLOCALE_H

typedef struct wisei_c_numbers {
    void *c, *prev; /* locale_t: the C numeric locale, and the thread's locale before */
} wisei_c_numbers;

/* Switches this thread's numbers to the C locale (a no-op if the locale cannot be made), and
 * back to what the thread had. */
void wisei_c_numbers_begin(wisei_c_numbers *s);
void wisei_c_numbers_end(wisei_c_numbers *s);

/* The same in parts, for a writer that switches at every record: make the locale once, enter
 * and leave it around each write, free it at the end. */
void wisei_c_numbers_open(wisei_c_numbers *s);
void wisei_c_numbers_enter(wisei_c_numbers *s);
void wisei_c_numbers_leave(wisei_c_numbers *s);
void wisei_c_numbers_close(wisei_c_numbers *s);

#endif
