package io.github.cnl.figures;

import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.awt.image.BufferedImage;
import org.jfree.chart.ChartRenderingInfo;
import org.jfree.chart.JFreeChart;
import org.jfree.chart.axis.ValueAxis;
import org.jfree.chart.plot.XYPlot;

/**
 * Gives an XY chart equal units per pixel on both axes at a given picture size, by widening the
 * axis range that is drawn more finely. The chart is laid out off screen to measure its data area.
 */
final class EqualAspect {

    private static final int PASSES = 4;

    private EqualAspect() {
    }

    /**
     * Widens one axis range (about its centre) so that a unit on x and a unit on y take the same
     * number of pixels once the chart is drawn at {@code width} x {@code height}.
     *
     * @param chart a chart with an XY plot whose axis ranges are set (modified)
     * @param width picture width in pixels
     * @param height picture height in pixels
     */
    static void apply(JFreeChart chart, int width, int height) {
        XYPlot plot = chart.getXYPlot();
        for (int pass = 0; pass < PASSES; pass++) {
            Rectangle2D area = dataArea(chart, width, height);
            ValueAxis xAxis = plot.getDomainAxis();
            ValueAxis yAxis = plot.getRangeAxis();
            double ux = xAxis.getRange().getLength() / area.getWidth();
            double uy = yAxis.getRange().getLength() / area.getHeight();
            if (Math.abs(ux - uy) <= 1e-4 * Math.max(ux, uy)) {
                return;
            }
            if (ux < uy) {
                widen(xAxis, uy * area.getWidth());
            } else {
                widen(yAxis, ux * area.getHeight());
            }
        }
    }

    /**
     * @param chart a chart with an XY plot
     * @param width picture width in pixels
     * @param height picture height in pixels
     * @return x units per pixel divided by y units per pixel when drawn at that size
     */
    static double unitsPerPixelRatio(JFreeChart chart, int width, int height) {
        Rectangle2D area = dataArea(chart, width, height);
        XYPlot plot = chart.getXYPlot();
        return (plot.getDomainAxis().getRange().getLength() / area.getWidth())
                / (plot.getRangeAxis().getRange().getLength() / area.getHeight());
    }

    private static void widen(ValueAxis axis, double length) {
        double centre = axis.getRange().getCentralValue();
        axis.setRange(centre - length / 2, centre + length / 2);
    }

    private static Rectangle2D dataArea(JFreeChart chart, int width, int height) {
        ChartRenderingInfo info = new ChartRenderingInfo();
        BufferedImage image = new BufferedImage(width, height, BufferedImage.TYPE_INT_RGB);
        Graphics2D g = image.createGraphics();
        try {
            chart.draw(g, new Rectangle2D.Double(0, 0, width, height), info);
        } finally {
            g.dispose();
        }
        return info.getPlotInfo().getDataArea();
    }
}
