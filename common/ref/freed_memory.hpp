// Keep freed memory in the process instead of handing it back to the kernel at every free.
#pragma once

namespace gt::ref {

// glibc gives blocks above 128 KiB their own mapping and unmaps them at free(), and trims the
// heap's top above its threshold: every variant's 8 MiB ideal image, its scene buffers and its
// images were faulted in again, page by page (a tenth of a demo's time, and the kernel's page
// zeroing on top). A process that verifies variant after variant calls this once: blocks up
// to 32 MiB (glibc's limit for the setting) then come from the heap, which keeps up to 1 GiB
// of free space for the next variant. Elsewhere than glibc it does nothing.
void keep_freed_memory();

} // namespace gt::ref
