#pragma once
// Decides which tool a contact acts as. The active tool (the one chosen in the tool dock)
// decides, except that a pen's eraser end erases and, when footprint mapping is on, camera
// contacts are classified by their shape (a finger pushes, a tissue blots) at the same time.
#include "Contact.h"
#include "FootprintClassifier.h"

namespace ug::input {

class ToolMapper
{
public:
    void setActiveTool(ToolHint tool) { m_activeTool = tool; }
    ToolHint activeTool() const { return m_activeTool; }
    void setFootprintMapping(bool on) { m_footprintMapping = on; }
    bool footprintMapping() const { return m_footprintMapping; }
    void setEraserEndErases(bool on) { m_eraserEndErases = on; }
    bool eraserEndErases() const { return m_eraserEndErases; }
    void setClassifier(const FootprintClassifier& classifier) { m_classifier = classifier; }
    const FootprintClassifier& classifier() const { return m_classifier; }

    ToolHint resolve(const Contact& contact) const;

private:
    ToolHint m_activeTool = ToolHint::Brush;
    bool m_footprintMapping = false;
    bool m_eraserEndErases = true;
    FootprintClassifier m_classifier;
};

} // namespace ug::input
