target_sources(canyon_core PRIVATE)
