package io.github.cnl.figures;

import java.awt.Color;
import java.awt.Paint;
import java.io.Serializable;
import org.jfree.chart.axis.AxisLocation;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.renderer.PaintScale;
import org.jfree.chart.title.PaintScaleLegend;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.chart.ui.RectangleInsets;

/**
 * Colours for context confidence: light yellow for the lowest confidence through green and blue to
 * dark purple for the highest (the viridis map reversed, so that more confident contexts are
 * darker, as in the paper's Figure 2), with a legend strip.
 */
final class ConfidenceScale implements PaintScale, Serializable {

    private static final long serialVersionUID = 1L;

    private static final Color[] STOPS = {
        new Color(0xFD, 0xE7, 0x25), new Color(0x5D, 0xC9, 0x63), new Color(0x21, 0x90, 0x8C),
        new Color(0x3B, 0x52, 0x8B), new Color(0x44, 0x01, 0x54),
    };

    private final double lower;
    private final double upper;

    /**
     * @param lowest the lowest confidence to show
     * @param highest the highest confidence to show; if equal to {@code lowest}, the scale spans one unit
     */
    ConfidenceScale(double lowest, double highest) {
        if (!Double.isFinite(lowest) || !Double.isFinite(highest) || highest < lowest) {
            throw new IllegalArgumentException("confidence bounds must be finite with lowest <= highest, got ["
                    + lowest + ", " + highest + "]");
        }
        lower = lowest;
        upper = highest > lowest ? highest : lowest + 1;
    }

    @Override
    public double getLowerBound() {
        return lower;
    }

    @Override
    public double getUpperBound() {
        return upper;
    }

    @Override
    public Paint getPaint(double value) {
        return color(value, 255);
    }

    /**
     * @param value a confidence (clamped to the scale)
     * @param alpha opacity in [0, 255]
     * @return its colour
     */
    Color color(double value, int alpha) {
        double t = (Math.min(upper, Math.max(lower, value)) - lower) / (upper - lower);
        double pos = t * (STOPS.length - 1);
        int i = Math.min(STOPS.length - 2, (int) Math.floor(pos));
        double f = pos - i;
        Color a = STOPS[i];
        Color b = STOPS[i + 1];
        return new Color(mix(a.getRed(), b.getRed(), f), mix(a.getGreen(), b.getGreen(), f),
                mix(a.getBlue(), b.getBlue(), f), alpha);
    }

    private static int mix(int a, int b, double f) {
        return (int) Math.round(a + (b - a) * f);
    }

    /** @return a vertical legend strip for the right edge of a chart, titled "confidence" */
    PaintScaleLegend legend() {
        NumberAxis axis = new NumberAxis("confidence");
        axis.setRange(lower, upper);
        axis.setLabelFont(ChartStyle.AXIS_LABEL);
        axis.setTickLabelFont(ChartStyle.TICK);
        if (upper - lower >= 2) {
            axis.setStandardTickUnits(NumberAxis.createIntegerTickUnits());
        }
        PaintScaleLegend legend = new PaintScaleLegend(this, axis);
        legend.setPosition(RectangleEdge.RIGHT);
        legend.setAxisLocation(AxisLocation.BOTTOM_OR_RIGHT);
        legend.setStripWidth(18);
        legend.setSubdivisionCount(128);
        legend.setStripOutlineVisible(true);
        legend.setMargin(new RectangleInsets(40, 12, 40, 4));
        legend.setBackgroundPaint(Color.WHITE);
        return legend;
    }
}
