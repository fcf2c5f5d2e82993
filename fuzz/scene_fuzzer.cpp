// Fuzzes the scene parser: LoadScene on `scene.yaml` next to copies of the shipped scene files
// (so `include: office.yaml` resolves), with the `--set` overrides of an optional file `set`
// (one per line), then the round trip SceneToYaml -> LoadScene, which must succeed and give the
// same text. Meshes are not opened (check_meshes off): mesh_fuzzer covers their import.
// Input: fuzz_input.h's multi-file format. Anything but semloc::InputError escaping is a bug.
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "core/error.h"
#include "fuzz/fuzz_input.h"
#include "scenes/scene.h"

namespace {

using semloc::fuzz::InputFile;

std::vector<std::string> Overrides(const std::vector<InputFile>& files) {
  std::vector<std::string> lines;
  for (const InputFile& file : files) {
    if (file.name != "set") continue;
    std::istringstream in{std::string(file.bytes)};
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  return lines;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static semloc::fuzz::ScratchFolder scratch("scene", semloc::fuzz::ShippedSceneFiles(""));
  const auto files = semloc::fuzz::SplitInput(data, size, "scene.yaml");
  if (!files) return -1;
  scratch.Reset(*files);
  semloc::scenes::LoadSceneOptions options;
  options.check_meshes = false;
  options.overrides = Overrides(*files);
  semloc::scenes::SceneDescription scene;
  try {
    scene = semloc::scenes::LoadScene(scratch.root() / "scene.yaml", options);
  } catch (const semloc::InputError& error) {
    semloc::fuzz::ReportRefusal(error);
    return 0;
  }
  const std::string text = semloc::scenes::SceneToYaml(scene);
  const std::filesystem::path again = scratch.root() / "round_trip.yaml";
  {
    std::ofstream out(again, std::ios::binary);
    out << text;
  }
  try {
    const std::string text_again =
        semloc::scenes::SceneToYaml(semloc::scenes::LoadScene(again, {.check_meshes = false}));
    if (text_again != text) {
      std::cerr << "SceneToYaml -> LoadScene -> SceneToYaml changed the scene:\n"
                << text << "\n---- became ----\n"
                << text_again << "\n";
      std::abort();
    }
  } catch (const semloc::InputError& error) {
    std::cerr << "LoadScene refused SceneToYaml's own output: " << error.what() << "\n"
              << text << "\n";
    std::abort();
  }
  return 0;
}
