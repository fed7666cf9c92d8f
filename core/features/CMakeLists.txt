target_sources(canyon_core PRIVATE feature_extraction.cpp feature_matchers.cpp scan_lines.cpp)
