/* The one body of every wise_*_default() whose struct is all zeros but its size (internal). */
#ifndef WISE_CORE_SIZED_H
#define WISE_CORE_SIZED_H

#include <string.h>

/* Returns a T zeroed with its size member set: what "start from the default" means. */
#define WISEI_RETURN_SIZED(T)                                                                      \
    do {                                                                                           \
        T v_;                                                                                      \
        memset(&v_, 0, sizeof v_);                                                                 \
        v_.size = sizeof v_;                                                                       \
        return v_;                                                                                 \
    } while (0)

#endif
