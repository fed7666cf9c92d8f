target_sources(canyon_core PRIVATE feature_extraction.cpp feature_matchers.cpp leaf_grid.cpp lego_features.cpp range_image.cpp
                                   ring_index.cpp ring_of_tangent.cpp scan_lines.cpp)
