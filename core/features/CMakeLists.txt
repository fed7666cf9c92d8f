target_sources(canyon_core PRIVATE feature_extraction.cpp scan_lines.cpp)
