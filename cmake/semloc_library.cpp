// libsemloc is made of the component libraries' objects (cmake/install.cmake links them whole);
// CMake needs one source file of its own for a library target, and this is it.
