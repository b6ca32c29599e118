// huge_pages.h - large allocations on transparent huge pages, ours and the
// GL driver's.
//
// Setup touches a volume's bytes in fresh memory three times (the read
// buffer, the empty-space pass's rows, llvmpipe's copy of the texture).
// With 4 KiB pages every first touch is a page fault, and on virtual
// machines whose host backs guest memory lazily one costs about 20 us:
// 455 MB then takes 2.4 s to read from the page cache. glibc asks the
// kernel for transparent huge pages for its large allocations when
// GLIBC_TUNABLES sets glibc.malloc.hugetlb=1, but it reads that only when
// a process starts. So where the kernel gives huge pages only on request
// (THP "madvise", Debian's default), volren executes itself once more with
// it set, before anything else runs.
#pragma once

namespace volren {

// Returns where nothing is to be done or the exec fails; otherwise the
// process image is replaced. Skipped where GLIBC_TUNABLES already names
// glibc.malloc.hugetlb (the user's choice, =0 turns this off), where THP
// is "always" or "never", under valgrind, and in an AddressSanitizer build.
void reexec_with_huge_pages(char** argv);

// What the running process has: "on", "off", "not offered by the kernel",
// or, in an AddressSanitizer build, "not asked for (...)".
const char* huge_pages_state();

}  // namespace volren
