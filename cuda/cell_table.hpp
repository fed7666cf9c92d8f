#pragma once
// An open-addressing table from a 64-bit voxel or grid-cell key to a run of entries (its first entry and
// how many there are): linear probing over a power-of-two number of slots, empty slots holding
// kInvalidVoxelKey. Parallel inserts place keys in slots in an order that can vary from run to run, but a
// lookup returns the same run either way, so everything computed through the table is deterministic.
#include <stddef.h>
#include <stdint.h>

#include "core/math/voxel_key.hpp"

namespace canyon::cuda {

struct CellRun {
  uint32_t start;
  uint32_t count;
};

struct CellSlot {
  uint64_t key;
  CellRun run;
};

struct CellTableView {
  const CellSlot* slots;
  uint32_t mask;  // slot count - 1
};

// Fibonacci hashing: the key's fields sit in separate bit ranges, and the multiply mixes them all into the
// high word.
CANYON_HD uint32_t cell_slot(uint64_t key, uint32_t mask) {
  return uint32_t((key * 0x9E3779B97F4A7C15ull) >> 32) & mask;
}

// At least twice as many slots as entries, so probe sequences stay short and always reach an empty slot.
inline uint32_t cell_table_slots(size_t entries) {
  uint32_t slots = 16;
  while (slots < 2 * entries) slots *= 2;
  return slots;
}

CANYON_HD bool find_run(const CellTableView& table, uint64_t key, CellRun& run) {
  if (key == kInvalidVoxelKey) return false;
  uint32_t slot = cell_slot(key, table.mask);
  for (;;) {
    const uint64_t k = table.slots[slot].key;
    if (k == key) {
      run = table.slots[slot].run;
      return true;
    }
    if (k == kInvalidVoxelKey) return false;
    slot = (slot + 1) & table.mask;
  }
}

#if defined(__CUDACC__)
// Each key is inserted exactly once (keys are the distinct heads of a sorted run list).
__device__ inline void insert_run(CellSlot* slots, uint32_t mask, uint64_t key, CellRun run) {
  uint32_t slot = cell_slot(key, mask);
  for (;;) {
    const unsigned long long prev = atomicCAS(reinterpret_cast<unsigned long long*>(&slots[slot].key),
                                              (unsigned long long)kInvalidVoxelKey, (unsigned long long)key);
    if (prev == kInvalidVoxelKey) {
      slots[slot].run = run;
      return;
    }
    slot = (slot + 1) & mask;
  }
}
#endif

}  // namespace canyon::cuda
