// Bytes the C heap holds right now (glibc's mallinfo2: small blocks plus mmapped large ones), for the
// memory figures of `scaling` and `soak`.
#pragma once

#include <malloc.h>

namespace bench {

inline double heapBytesInUse() {
    const struct mallinfo2 m = mallinfo2();
    return double(m.uordblks) + double(m.hblkhd);
}

}  // namespace bench
