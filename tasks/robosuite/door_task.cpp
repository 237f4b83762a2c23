// door: placeholder while the door task is written.
#include "tasks.hpp"
#include <lwm/error.hpp>
namespace lwm::robosuite {
std::unique_ptr<Task> make_door(const FamilyOptions&) { throw Error("robosuite/door: not yet"); }
}  // namespace lwm::robosuite
