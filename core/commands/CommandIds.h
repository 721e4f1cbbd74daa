#pragma once
// One enum of undo-merge ids: commands merge only with the same id and the same target.
namespace ug::core {

enum CommandId : int {
    CmdNoMerge = -1,
    CmdLayerOpacity = 1,
    CmdLayerDryingSpeed,
    CmdLayerName,
    CmdProjectSettings,
    CmdReferenceOpacity,
    CmdFrameMeta,
};

} // namespace ug::core
