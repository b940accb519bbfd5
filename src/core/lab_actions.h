// The wave lab's rows of the action table (action_table.cpp): their scene functions, one an
// action. labItemWith (action_table.h) builds the item they place.
#pragma once

#include "core/action_table.h"

namespace sumyeon {

ActionResult runWall(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runSlits(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runBlock(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runDisc(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runMedium(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runSource(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runLineSource(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runMoveLab(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runRemoveLab(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runClearLab(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runProbe(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runRemoveProbe(ActionHost& host, const Params& params, const ActionInput& in);
ActionResult runClearProbes(ActionHost& host, const Params& params, const ActionInput& in);

}  // namespace sumyeon
