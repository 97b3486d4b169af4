//! [`Arena`]: the allocator of trigger components. A trigger call allocates
//! a handful of small blocks (the reason, and for an unbound trigger the
//! context's strings, which the host writes through `cabi_realloc`) and
//! frees them before the next call. The arena hands them out by bumping an
//! offset in a static buffer; freeing the last block handed out moves the
//! offset back, and the arena starts over when no block is live, so a call
//! costs no free-list work. Blocks that outlive their calls (a binding's
//! parameters) stay where they are, below the offset; once the buffer is
//! used up, blocks come from the system allocator, as do blocks larger than
//! the buffer.

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::{Cell, UnsafeCell};

/// Bytes of the static buffer.
const SIZE: usize = 64 << 10;

/// A bump allocator over a static buffer, reset when nothing is live.
pub struct Arena {
    buffer: UnsafeCell<[u8; SIZE]>,
    /// Offset of the first free byte.
    top: Cell<usize>,
    /// Blocks of the buffer not freed yet.
    live: Cell<usize>,
}

// SAFETY: components run on one thread (wasm32-wasip2 has no threads here);
// the cells are never touched concurrently.
unsafe impl Sync for Arena {}

impl Arena {
    /// An empty arena (for a `static`).
    pub const fn new() -> Self {
        Self {
            buffer: UnsafeCell::new([0; SIZE]),
            top: Cell::new(0),
            live: Cell::new(0),
        }
    }

    fn base(&self) -> usize {
        self.buffer.get() as usize
    }

    fn owns(&self, ptr: *mut u8) -> bool {
        let p = ptr as usize;
        p >= self.base() && p < self.base() + SIZE
    }
}

impl Default for Arena {
    fn default() -> Self {
        Self::new()
    }
}

unsafe impl GlobalAlloc for Arena {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let base = self.base();
        let start = (base + self.top.get()).next_multiple_of(layout.align()) - base;
        match start.checked_add(layout.size()) {
            Some(end) if end <= SIZE => {
                self.top.set(end);
                self.live.set(self.live.get() + 1);
                // SAFETY: `start..end` lies inside the buffer and is handed out once.
                unsafe { (self.buffer.get() as *mut u8).add(start) }
            }
            // SAFETY: forwarded with the caller's layout.
            _ => unsafe { System.alloc(layout) },
        }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        if self.owns(ptr) {
            let live = self.live.get() - 1;
            self.live.set(live);
            let offset = ptr as usize - self.base();
            if live == 0 {
                self.top.set(0);
            } else if offset + layout.size() == self.top.get() {
                // The last block handed out: its bytes are free again.
                self.top.set(offset);
            }
        } else {
            // SAFETY: the block came from `System` with this layout.
            unsafe { System.dealloc(ptr, layout) }
        }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if self.owns(ptr) {
            let offset = ptr as usize - self.base();
            // The last block handed out grows or shrinks in place.
            if offset + layout.size() == self.top.get() && offset + new_size <= SIZE {
                self.top.set(offset + new_size);
                return ptr;
            }
        }
        // SAFETY: `GlobalAlloc::realloc`'s own contract: a new block, the
        // bytes copied, the old block freed (through `dealloc` above).
        unsafe {
            let new_layout = Layout::from_size_align_unchecked(new_size, layout.align());
            let new = self.alloc(new_layout);
            if !new.is_null() {
                std::ptr::copy_nonoverlapping(ptr, new, layout.size().min(new_size));
                self.dealloc(ptr, layout);
            }
            new
        }
    }
}
