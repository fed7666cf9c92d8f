#pragma once
// How many heap blocks this process has asked for so far (malloc, calloc, realloc, aligned allocations, and
// operator new, which comes through malloc). Only a benchmark that links heap_allocations.cpp counts: it puts
// counting wrappers in front of glibc's allocator, which still does the work.
#include <cstddef>

namespace canyon::bench {

std::size_t heap_allocations();

}  // namespace canyon::bench
