// buoyscope's shipped files (scenarios/, scripts/, sweeps/, shaders/), found relative to the
// program itself (executable_path(), core/process.hpp), never through a path compiled in: an
// installed program PREFIX/bin/buoyscope reads PREFIX/share/buoyscope/, a build tree
// BUILD/buoyscope reads BUILD/share/buoyscope/ (links to the source's assets/ and shaders/, made at
// configure time). BUOYSCOPE_DATA_DIR overrides both (a folder with the same layout).
#pragma once

#include <string>
#include <vector>

namespace bs {

// The file of the code itself (the program, or the Python module that holds it), "" when unknown.
std::string module_path();
// The folders searched, in order (for the Python module also beside and above its .so).
std::vector<std::string> resource_dirs();
// The first of resource_dirs() that exists; throws InputError naming the places searched.
std::string resource_dir();
// resource_dir() + "/" + rel; throws InputError when that file does not exist.
std::string resource_path(const std::string& rel);

}  // namespace bs
