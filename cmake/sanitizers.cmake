# CANYON_SANITIZE: a -fsanitize= list (address,undefined, or thread) for the compile and link of every target.
# CANYON_FUZZ: the libFuzzer targets of tests/fuzz (clang only); canyon itself is then instrumented for the fuzzer,
# ASan and UBSan. Both are off by default, so the normal build is unchanged.
set(CANYON_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined or thread (empty: none)")
option(CANYON_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang)" OFF)

set(canyon_sanitizers "${CANYON_SANITIZE}")
if(CANYON_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CANYON_FUZZ=ON needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  if(canyon_sanitizers AND NOT canyon_sanitizers STREQUAL "address,undefined")
    message(FATAL_ERROR "CANYON_FUZZ=ON builds with address,undefined; leave CANYON_SANITIZE empty")
  endif()
  set(canyon_sanitizers "address,undefined")
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fsanitize=fuzzer-no-link>)
endif()

if(canyon_sanitizers)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fsanitize=${canyon_sanitizers}>
                      $<$<COMPILE_LANGUAGE:CXX>:-fno-omit-frame-pointer>)
  add_link_options(-fsanitize=${canyon_sanitizers})
  # UBSan only prints and goes on by default; a finding must fail the test or the fuzz run.
  if(canyon_sanitizers MATCHES "undefined")
    add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-fno-sanitize-recover=undefined>)
  endif()
endif()
