#pragma once

#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace waymark::vda {

// One entry of the state's `errors` array (VDA 5050 §6.10.5): a type from the spec's list
// ("validationError", "orderError", "orderUpdateError", "noRouteError", "noOrderToCancel") or
// one of the bridge's own, the references that locate it, and a description for people.
struct VdaError {
    std::string type;
    std::string description;
    std::vector<std::pair<std::string, std::string>> references; // referenceKey, referenceValue
    bool fatal = false;                                          // errorLevel FATAL, else WARNING
};

// Returns the error as an element of the state's `errors` array.
nlohmann::ordered_json errorToJson(const VdaError& error);

// An order or action the vehicle refuses: what the state reports, nothing else changes.
class VdaRejection : public std::runtime_error {
  public:
    explicit VdaRejection(VdaError e) : std::runtime_error(e.description), error_(std::move(e)) {}
    const VdaError& error() const { return error_; }

  private:
    VdaError error_;
};

} // namespace waymark::vda
