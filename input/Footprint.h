#pragma once
// The area a contact covers, as a small weight mask on the canvas grid. It exists so that
// every source (a touch ellipse, an FTIR blob warped from camera to canvas, a recorded
// session) hands the paint one shape description in canvas millimetres, whatever the device.
#include <QByteArray>
#include <QPointF>

namespace ug::input {

class Footprint
{
public:
    Footprint() = default;
    // A mask of width x height cells of cellMm each; cell (0, 0) has its top-left corner at originMm.
    Footprint(QPointF originMm, double cellMm, int width, int height);

    bool isEmpty() const { return m_width <= 0 || m_height <= 0; }
    QPointF originMm() const { return m_originMm; }
    void setOriginMm(QPointF originMm) { m_originMm = originMm; }
    double cellMm() const { return m_cellMm; }
    int width() const { return m_width; }
    int height() const { return m_height; }

    // Weight of a cell, 0 (outside) .. 255 (fully inside). Row-major bytes.
    quint8 weight(int x, int y) const;
    void setWeight(int x, int y, quint8 weight);
    const QByteArray& weights() const { return m_weights; }
    // Replaces the mask bytes; false (and unchanged) when the size does not match width*height.
    bool setWeights(const QByteArray& weights);

    // Sum of weights / 255 times the cell area: the covered area in mm^2.
    double areaMm2() const;
    int coveredCells() const;

    // A filled ellipse (soft 1-cell edge) centred on centreMm, diameters in mm, rotation in degrees.
    static Footprint ellipse(QPointF centreMm, double diameterXMm, double diameterYMm, double rotationDeg,
                             double cellMm);

    friend bool operator==(const Footprint& a, const Footprint& b);

private:
    QPointF m_originMm;
    double m_cellMm = 0.0;
    int m_width = 0;
    int m_height = 0;
    QByteArray m_weights;
};

} // namespace ug::input
