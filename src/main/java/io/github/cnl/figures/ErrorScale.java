package io.github.cnl.figures;

import io.github.cnl.experiment.Columns;
import java.awt.Color;
import java.awt.Shape;
import java.util.Collection;
import java.util.IdentityHashMap;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import org.jfree.chart.LegendItem;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.chart.renderer.xy.XYErrorRenderer;
import org.jfree.data.xy.YIntervalSeries;
import org.jfree.data.xy.YIntervalSeriesCollection;

/**
 * How a comparison figure draws its mean goal errors: on a logarithmic axis when they span a decade
 * or more (and are all &gt; 0), on a linear axis from 0 otherwise. On the log axis a point sits at
 * log10 of its mean and an error bar whose lower end would fall below a tenth of the mean is cut
 * there; a mean below {@link #FLOOR_PERCENT} (an exact solver's 5e-9 %, say) is drawn at the floor
 * with its marker over a downward arrow, and the legend says so, instead of stretching the axis
 * over decades that no other point uses.
 *
 * <p>One scale serves one figure: it remembers which points it put at the floor.
 */
final class ErrorScale {

    /** The ratio of the largest to the smallest mean from which the axis is logarithmic. */
    static final double LOG_FROM_RATIO = 10;
    /** On the log axis, an error bar's lower end is at least the mean divided by this. */
    static final double LOWEST_BAR_FRACTION = 10;
    /**
     * The lowest error drawn on the log axis, in % of the reach diameter: a mean below it is drawn
     * at it, marked. Below every closed-loop mean of the committed comparisons (the lowest, 2
     * joints after 5 attempts, is about 1e-4 %).
     */
    static final double FLOOR_PERCENT = 1e-5;

    private final boolean log;
    private final Map<YIntervalSeries, Set<Integer>> atFloor = new IdentityHashMap<>();

    private ErrorScale(boolean log) {
        this.log = log;
    }

    /**
     * The scale that fits some means: logarithmic when they are all &gt; 0 and span a decade, the
     * means below the floor counted at the floor.
     *
     * @param means the means to draw, at least one
     * @return the scale that fits them
     */
    static ErrorScale fit(Collection<Double> means) {
        double min = Double.POSITIVE_INFINITY;
        double max = 0;
        for (double m : means) {
            min = Math.min(min, m);
            max = Math.max(max, m);
        }
        return new ErrorScale(min > 0 && max / Math.max(min, FLOOR_PERCENT) >= LOG_FROM_RATIO);
    }

    /** {@return whether the axis is logarithmic} */
    boolean log() {
        return log;
    }

    /**
     * Adds a point with its error bar of one standard deviation; on the log axis a mean below the
     * floor goes at the floor, without a bar below it, and is remembered.
     *
     * @param series the series
     * @param x the point's x position
     * @param spread the point's mean and standard deviation
     */
    void add(YIntervalSeries series, double x, Spread spread) {
        double mean = spread.mean();
        if (!log) {
            series.add(x, mean, mean - spread.std(), mean + spread.std());
            return;
        }
        double floor = Math.log10(FLOOR_PERCENT);
        if (mean < FLOOR_PERCENT) {
            series.add(x, floor, floor, Math.max(floor, Math.log10(mean + spread.std())));
            atFloor.computeIfAbsent(series, s -> new TreeSet<>()).add(series.getItemCount() - 1);
            return;
        }
        double low = Math.max(Math.max(mean - spread.std(), mean / LOWEST_BAR_FRACTION), FLOOR_PERCENT);
        series.add(x, Math.log10(mean), Math.log10(low), Math.log10(mean + spread.std()));
    }

    /**
     * Whether a point was drawn at the floor.
     *
     * @param series a series given to {@link #add}
     * @param item the point's index in it
     * @return whether its mean is below the floor
     */
    boolean atFloor(YIntervalSeries series, int item) {
        return atFloor.getOrDefault(series, Set.of()).contains(item);
    }

    /** {@return whether any point was drawn at the floor} */
    boolean anyAtFloor() {
        return !atFloor.isEmpty();
    }

    /** {@return the y axis of mean goal errors, labelled with its unit (and "log" when it is logarithmic)} */
    NumberAxis axis() {
        String label = Columns.axisLabel("mean_error");
        if (log) {
            return LogScaleAxis.round("mean goal error (% of reach diameter 2L), log");
        }
        NumberAxis axis = new NumberAxis(label);
        axis.setAutoRangeIncludesZero(true);
        axis.setAutoRangeStickyZero(false);
        return axis;
    }

    /**
     * The figures' renderer of means with error bars ({@link ChartStyle#errorBars(double)}) whose
     * points at the floor keep their series' marker over a downward arrow
     * ({@link ChartStyle#belowFloor}).
     *
     * @param data the series drawn, each given to {@link #add}
     * @param capLength the length of an error bar's caps, in pixels
     * @return the renderer
     */
    XYErrorRenderer renderer(YIntervalSeriesCollection data, double capLength) {
        XYErrorRenderer renderer = new XYErrorRenderer() {
            private static final long serialVersionUID = 1L;

            @Override
            public Shape getItemShape(int row, int column) {
                Shape shape = super.getItemShape(row, column);
                return atFloor(data.getSeries(row), column) ? ChartStyle.belowFloor(shape) : shape;
            }
        };
        return ChartStyle.errorBars(renderer, capLength);
    }

    /** {@return the legend entry of the points at the floor: a grey marker over an arrow} */
    static LegendItem floorLegend() {
        return new LegendItem("mean below " + LogScaleAxis.label(FLOOR_PERCENT) + " %, drawn at it", null, null, null,
                ChartStyle.belowFloor(ChartStyle.shape(0)), Color.DARK_GRAY);
    }
}
