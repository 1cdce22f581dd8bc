#include "coco_dataset.hpp"

#include <nlohmann/json.hpp>

namespace curvesmooth::cli {

std::string merge_coco(const std::vector<std::string>& parts) {
  nlohmann::ordered_json dataset = {{"images", nlohmann::ordered_json::array()},
                                    {"categories", nlohmann::ordered_json::array()},
                                    {"annotations", nlohmann::ordered_json::array()}};
  long long next_id = 1;
  for (const std::string& part : parts) {
    if (part.empty()) continue;
    nlohmann::ordered_json coco = nlohmann::ordered_json::parse(part);
    for (auto& image : coco["images"]) dataset["images"].push_back(std::move(image));
    if (dataset["categories"].empty()) dataset["categories"] = coco["categories"];
    for (auto& annotation : coco["annotations"]) {
      annotation["id"] = next_id++;
      dataset["annotations"].push_back(std::move(annotation));
    }
  }
  // replace: a file name that is not UTF-8 must not make the dataset unwritable
  return dataset.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace) + "\n";
}

}  // namespace curvesmooth::cli
