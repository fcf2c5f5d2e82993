// Compiles nothing: the object library exists to build the test binaries' shared precompiled
// header (tests/CMakeLists.txt).
