package io.github.cnl.experiment;

import java.util.Collection;
import org.jfree.chart.axis.NumberAxis;
import org.jfree.data.xy.YIntervalSeries;

/**
 * How a comparison figure draws its mean goal errors: on a logarithmic axis when they span a decade
 * or more (and are all &gt; 0), on a linear axis from 0 otherwise. On the log axis a point sits at
 * log10 of its mean and an error bar whose lower end would fall below a tenth of the mean is cut
 * there.
 */
final class ErrorScale {

    /** The ratio of the largest to the smallest mean from which the axis is logarithmic. */
    static final double LOG_FROM_RATIO = 10;
    /** On the log axis, an error bar's lower end is at least the mean divided by this. */
    static final double LOWEST_BAR_FRACTION = 10;

    private final boolean log;

    private ErrorScale(boolean log) {
        this.log = log;
    }

    /**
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
        return new ErrorScale(min > 0 && max / min >= LOG_FROM_RATIO);
    }

    /** @return whether the axis is logarithmic */
    boolean log() {
        return log;
    }

    /**
     * Adds a point with its error bar of one standard deviation.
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
        double low = Math.max(mean - spread.std(), mean / LOWEST_BAR_FRACTION);
        series.add(x, Math.log10(mean), Math.log10(low), Math.log10(mean + spread.std()));
    }

    /** @return the y axis of mean goal errors, labelled with its unit (and "log" when it is logarithmic) */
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
}
