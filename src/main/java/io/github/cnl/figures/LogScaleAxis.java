package io.github.cnl.figures;

import java.awt.Graphics2D;
import java.awt.geom.Rectangle2D;
import java.math.BigDecimal;
import java.math.MathContext;
import java.util.ArrayList;
import java.util.List;
import org.jfree.chart.axis.AxisState;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.axis.NumberTick;
import org.jfree.chart.axis.Tick;
import org.jfree.chart.ui.RectangleEdge;
import org.jfree.chart.ui.TextAnchor;

/**
 * An axis for positive data already drawn at log10(v): its ticks are labelled with v itself, at
 * given values (the learning-situation counts of a comparison, say) or at round values (1, 2, 5
 * times a power of ten; 1, 2, 3, 5 over at most a decade and a half; only the powers of ten over
 * more than three decades). Every label is written in plain decimals ({@code 0.00001}, never
 * {@code 1E-5}), so that the labels of one axis share one format.
 */
final class LogScaleAxis extends NumberAxis {

    private static final long serialVersionUID = 1L;

    /** Over more decades than this, only powers of ten get a round tick. */
    private static final double DECADES_FOR_1_2_5 = 3;
    /** Over at most this many decades, 3 times a power of ten gets a round tick too. */
    private static final double DECADES_FOR_1_2_3_5 = 1.5;

    /** The tick values, or null for round ones. */
    private final double[] values;

    private LogScaleAxis(String label, double[] values) {
        super(label);
        this.values = values == null ? null : values.clone();
        setAutoRangeIncludesZero(false);
        setAutoRangeStickyZero(false);
    }

    /**
     * @param label the axis label
     * @return an axis with ticks at round values
     */
    static LogScaleAxis round(String label) {
        return new LogScaleAxis(label, null);
    }

    /**
     * @param label the axis label
     * @param values the tick values, each &gt; 0
     * @return an axis with ticks at exactly these values
     */
    static LogScaleAxis at(String label, double[] values) {
        return new LogScaleAxis(label, values);
    }

    /**
     * @param low the lowest drawn position, log10(v)
     * @param high the highest drawn position
     * @return the round values of v inside [10^low, 10^high], increasing
     */
    static List<Double> roundValues(double low, double high) {
        List<Double> ticks = new ArrayList<>();
        double decades = high - low;
        double[] steps = decades > DECADES_FOR_1_2_5 ? new double[] {1}
                : decades > DECADES_FOR_1_2_3_5 ? new double[] {1, 2, 5} : new double[] {1, 2, 3, 5};
        for (int exponent = (int) Math.floor(low); exponent <= Math.ceil(high); exponent++) {
            for (double step : steps) {
                double at = Math.log10(step) + exponent;
                if (at >= low && at <= high) {
                    ticks.add(Double.parseDouble(step + "E" + exponent));
                }
            }
        }
        return ticks;
    }

    /**
     * A tick's label: at most 6 significant digits, in plain decimals, without trailing zeros.
     *
     * @param value a tick value, finite
     * @return its label, e.g. {@code 0.00001}, {@code 0.2} or {@code 1000}
     */
    static String label(double value) {
        return new BigDecimal(value).round(new MathContext(6)).stripTrailingZeros().toPlainString();
    }

    @Override
    public List<? extends Tick> refreshTicks(Graphics2D g2, AxisState state, Rectangle2D dataArea, RectangleEdge edge) {
        boolean horizontal = RectangleEdge.isTopOrBottom(edge);
        TextAnchor anchor = horizontal ? TextAnchor.TOP_CENTER : TextAnchor.CENTER_RIGHT;
        List<NumberTick> ticks = new ArrayList<>();
        List<Double> shown = new ArrayList<>();
        if (values == null) {
            shown.addAll(roundValues(getLowerBound(), getUpperBound()));
        } else {
            for (double v : values) {
                if (getRange().contains(Math.log10(v))) {
                    shown.add(v);
                }
            }
        }
        for (double v : shown) {
            ticks.add(new NumberTick(Math.log10(v), label(v), anchor, TextAnchor.CENTER, 0.0));
        }
        return ticks;
    }
}
