//! Transparent huge pages for the large arrays of a world's spatial index.
//!
//! A field evaluation at a random place of a world of 10⁶ obstacles reads a few cache lines
//! of the index at unrelated addresses, tens of megabytes apart. With 4 KiB pages each of
//! them also misses the processor's translation buffers (a few thousand entries: 8–16 MB
//! of 4 KiB pages), and the page walk costs about as much as the miss itself. An array asked
//! for here is advised to the kernel as huge-page memory (`madvise(MADV_HUGEPAGE)`, Linux;
//! 2 MiB pages, so tens of entries cover the index) before it is first written, so that its
//! pages are faulted in huge where the system allows it (`/sys/kernel/mm/transparent_hugepage/enabled`
//! set to `always` or `madvise`). It is a hint: it changes no value, and where it is refused
//! or the target is not Linux nothing happens.

/// Arrays at least this large are advised (smaller ones sit in a few pages anyway).
pub const HUGE_MIN_BYTES: usize = 4 << 20;

/// An empty vector with room for `n` items, its memory advised as huge pages when it is at
/// least [`HUGE_MIN_BYTES`] (fill it without growing past `n`).
pub fn vec_with_capacity<T>(n: usize) -> Vec<T> {
    let v: Vec<T> = Vec::with_capacity(n);
    let bytes = v.capacity().saturating_mul(std::mem::size_of::<T>());
    if bytes >= HUGE_MIN_BYTES {
        advise(v.as_ptr().cast::<u8>(), bytes);
    }
    v
}

/// Advise the huge-page-aligned part of `[p, p + bytes)`.
#[cfg(target_os = "linux")]
fn advise(p: *const u8, bytes: usize) {
    /// The huge page size the advice aims at (x86-64 and most aarch64 kernels).
    const HUGE_PAGE: usize = 2 << 20;
    let start = (p as usize).next_multiple_of(HUGE_PAGE);
    let end = (p as usize + bytes) / HUGE_PAGE * HUGE_PAGE;
    if end > start {
        // SAFETY: the range lies inside the vector's own allocation (its capacity); MADV_HUGEPAGE
        // only changes how its pages are backed, never their contents (pages the allocator
        // reuses keep theirs), and its failure is ignored.
        unsafe {
            libc::madvise(p.wrapping_add(start - p as usize) as *mut libc::c_void, end - start, libc::MADV_HUGEPAGE);
        }
    }
}

#[cfg(not(target_os = "linux"))]
fn advise(_: *const u8, _: usize) {}
