target_sources(canyon_core PRIVATE scan_lines.cpp)
