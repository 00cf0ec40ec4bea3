package io.github.cnl.figures;

import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.jfree.chart.axis.AxisState;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTick;
import org.jfree.chart.axis.Tick;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.chart.ui.TextAnchor;

/**
 * An axis for data already drawn at log10(1 + x): its ticks sit at round values of x (0, 1, 2, 5,
 * 10, ... or, over more than three decades, the powers of ten) and are labelled with x itself.
 */
final class LogOnePlusAxis extends NumberAxis {

    private static final long serialVersionUID = 1L;

    /** Over more decades than this, only powers of ten get a tick. */
    private static final double DECADES_FOR_1_2_5 = 3;

    /** @param label the axis label */
    LogOnePlusAxis(String label) {
        super(label);
    }

    /**
     * @param low the lowest drawn position, log10(1 + x)
     * @param high the highest drawn position
     * @return the values of x that get a tick, increasing
     */
    static List<Double> tickValues(double low, double high) {
        List<Double> values = new ArrayList<>();
        double[] steps = high - low > DECADES_FOR_1_2_5 ? new double[] {1} : new double[] {1, 2, 5};
        if (low <= 0 && 0 <= high) {
            values.add(0.0);
        }
        for (double decade = 1; Math.log10(1 + decade) <= high; decade *= 10) {
            for (double step : steps) {
                double v = step * decade;
                double at = Math.log10(1 + v);
                if (at >= low && at <= high) {
                    values.add(v);
                }
            }
        }
        return values;
    }

    @Override
    public List<? extends Tick> refreshTicks(Graphics2D g2, AxisState state, Rectangle2D dataArea, RectangleEdge edge) {
        boolean horizontal = RectangleEdge.isTopOrBottom(edge);
        TextAnchor anchor = horizontal ? TextAnchor.TOP_CENTER : TextAnchor.CENTER_RIGHT;
        List<NumberTick> ticks = new ArrayList<>();
        for (double v : tickValues(getLowerBound(), getUpperBound())) {
            ticks.add(new NumberTick(Math.log10(1 + v), String.format(Locale.ROOT, "%,d", (long) v), anchor,
                    TextAnchor.CENTER, 0.0));
        }
        return ticks;
    }
}
