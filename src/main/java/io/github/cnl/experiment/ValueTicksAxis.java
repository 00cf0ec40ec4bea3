package io.github.cnl.experiment;

import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.util.ArrayList;
import java.util.List;
import org.jfree.chart.axis.AxisState;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTick;
import org.jfree.chart.axis.Tick;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.chart.ui.TextAnchor;

/** A number axis whose ticks sit exactly at given values (e.g. the joints of a sweep: 2, 3, 6, 10, 20, 30). */
final class ValueTicksAxis extends NumberAxis {

    private static final long serialVersionUID = 1L;

    private final double[] values;

    /**
     * @param label the axis label
     * @param values the tick values, in increasing order
     */
    ValueTicksAxis(String label, double[] values) {
        super(label);
        this.values = values.clone();
    }

    @Override
    public List<? extends Tick> refreshTicks(Graphics2D g2, AxisState state, Rectangle2D dataArea, RectangleEdge edge) {
        List<NumberTick> ticks = new ArrayList<>(values.length);
        boolean horizontal = RectangleEdge.isTopOrBottom(edge);
        TextAnchor anchor = horizontal ? TextAnchor.TOP_CENTER : TextAnchor.CENTER_RIGHT;
        for (double v : values) {
            if (getRange().contains(v)) {
                ticks.add(new NumberTick(v, Columns.number(v), anchor, TextAnchor.CENTER, 0.0));
            }
        }
        return ticks;
    }
}
