#include <cstdio>

#include "commands.h"
#include "error.h"

namespace holo::cli {

int exit_on_error(Exit other, const std::function<int()>& body, const std::string& context) {
  const std::string lead = "holorecon: " + (context.empty() ? "" : context + ": ");
  try {
    return body();
  } catch (const OutputError& e) {
    std::fprintf(stderr, "%s%s\n", lead.c_str(), e.what());
    return kCannotWrite;
  } catch (const InternalStageError& e) {
    std::fprintf(stderr, "%s%s\n", lead.c_str(), e.what());
    return kInternal;
  } catch (const InputError& e) {
    std::fprintf(stderr, "%s%s\n", lead.c_str(), e.what());
    return kBadInput;
  } catch (const Error& e) {
    std::fprintf(stderr, "%s%s\n", lead.c_str(), e.what());
    return other;
  }
}

}  // namespace holo::cli
