// The families the analytic solver knows, tried in this order (the first that matches is used).
#include <simox/plugins/ik_analytic/closed_form_family.hpp>
#include <simox/plugins/ik_analytic/panda_type_family.hpp>
#include <simox/plugins/ik_analytic/ur_type_family.hpp>

namespace simox::ik
{

std::vector<std::unique_ptr<ClosedFormFamily>> makeClosedFormFamilies()
{
    std::vector<std::unique_ptr<ClosedFormFamily>> families;
    families.push_back(std::make_unique<UrTypeFamily>());
    families.push_back(std::make_unique<PandaTypeFamily>());
    return families;
}

} // namespace simox::ik
