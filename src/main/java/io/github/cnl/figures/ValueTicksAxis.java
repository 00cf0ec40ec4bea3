package io.github.cnl.figures;

import io.github.cnl.experiment.Columns;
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

/**
 * A number axis whose ticks sit exactly at given values (e.g. the joints of a sweep: 2, 3, 6, 10, 20, 30),
 * labelled with the values or with given labels.
 */
final class ValueTicksAxis extends NumberAxis {

    private static final long serialVersionUID = 1L;

    private final double[] values;
    private final String[] labels;

    /**
     * An axis whose ticks are labelled with their values.
     *
     * @param label the axis label
     * @param values the tick values, in increasing order
     */
    ValueTicksAxis(String label, double[] values) {
        this(label, values, java.util.Arrays.stream(values).mapToObj(Columns::number).toArray(String[]::new));
    }

    /**
     * An axis whose ticks have their own labels.
     *
     * @param label the axis label
     * @param values the tick values, in increasing order
     * @param labels the label of each tick, as many as values
     */
    ValueTicksAxis(String label, double[] values, String[] labels) {
        super(label);
        if (labels.length != values.length) {
            throw new IllegalArgumentException("one label per tick value, got " + labels.length + " labels for "
                    + values.length + " values");
        }
        this.values = values.clone();
        this.labels = labels.clone();
    }

    @Override
    public List<? extends Tick> refreshTicks(Graphics2D g2, AxisState state, Rectangle2D dataArea, RectangleEdge edge) {
        List<NumberTick> ticks = new ArrayList<>(values.length);
        boolean horizontal = RectangleEdge.isTopOrBottom(edge);
        TextAnchor anchor = horizontal ? TextAnchor.TOP_CENTER : TextAnchor.CENTER_RIGHT;
        for (int i = 0; i < values.length; i++) {
            if (getRange().contains(values[i])) {
                ticks.add(new NumberTick(values[i], labels[i], anchor, TextAnchor.CENTER, 0.0));
            }
        }
        return ticks;
    }
}
