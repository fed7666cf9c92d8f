canyon_test(test_kdtree test_kdtree.cpp)
