package io.github.cnl.tasks.table;

import io.github.cnl.core.AnswerMode;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.LearnerOptions;
import io.github.cnl.core.model.ArtificialSpread;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * How a user's table is learnt: the learner's parameters that a table leaves free, and how many
 * passes over its rows. {@link #defaults()} are the settings measured on benchmark tables
 * (docs/SPECIFICATION.md §15); {@link #config(TableTask, long)} turns settings into the learner's
 * configuration for a table, with the scales taken from the file rather than from the rows as they
 * arrive: every input's range is its column's smallest and largest value in the training table
 * (fixed perception ranges, with the artificial situations' spread in those units,
 * {@link ArtificialSpread#SPANS}), and every output's error margin is {@code marginFraction} of its
 * column's span. So the result does not depend on the units of the columns (inputs or outputs
 * rescaled by 10<sup>-3</sup> or 10<sup>-100</sup> are learnt alike, up to rounding); where it
 * cannot be so, {@link #warnings(TableTask)} says why.
 *
 * <p>For a command line: {@code learn} uses {@link #defaults()} with any option the user gives
 * replacing one value ({@link #withPrecisionRange} and the others), builds the configuration with
 * {@link #config(TableTask, long)} and learns {@link #passes()} passes; a tuning loop builds other
 * settings the same way.
 *
 * @param precisionRange ρ in (0, 1]: a new context reaches ρ of each input's range either side
 * @param neighborhoodMultiplier k_N &ge; 0: cooperation within k_N creation radii (0: none)
 * @param marginFraction each output's error margin ε as a fraction of its column's span, in (0, 1]
 * @param passes passes over the training rows, &ge; 1
 * @param answer how predictions are answered
 */
public record TableSettings(double precisionRange, double neighborhoodMultiplier, double marginFraction, int passes,
        AnswerMode answer) {

    /** The defaults' precision range ρ, measured on the benchmark tables. */
    public static final double DEFAULT_PRECISION_RANGE = 0.02;
    /** The defaults' neighbourhood multiplier k_N, measured on the benchmark tables. */
    public static final double DEFAULT_NEIGHBORHOOD_MULTIPLIER = 0;
    /** The defaults' error margin, as a fraction of each output's span, measured on the benchmark tables. */
    public static final double DEFAULT_MARGIN_FRACTION = 0.02;
    /** The defaults' number of passes over the rows, measured on the benchmark tables. */
    public static final int DEFAULT_PASSES = 1;
    /** The defaults' answer, measured on the benchmark tables. */
    public static final AnswerMode DEFAULT_ANSWER = AnswerMode.POOLED;
    /** The most passes accepted. */
    public static final int MAX_PASSES = 1000;
    /**
     * Where a column's values are this many times larger than its span, the doubles near them are
     * too coarse to tell its values apart to the learner's precision: {@link #warnings} says so.
     */
    static final double OFFSET_WARNING = 1e9;

    /**
     * Checks every value; the messages name it and the accepted range.
     *
     * @param precisionRange ρ in (0, 1]
     * @param neighborhoodMultiplier k_N, finite and &ge; 0
     * @param marginFraction in (0, 1]
     * @param passes in [1, {@value #MAX_PASSES}]
     * @param answer how predictions are answered
     * @throws IllegalArgumentException if a value is out of its range or the answer is null
     */
    public TableSettings {
        LearnerOptions.PRECISION_RANGE.check(precisionRange);
        LearnerOptions.NEIGHBORHOOD_MULTIPLIER.check(neighborhoodMultiplier);
        if (!(marginFraction > 0 && marginFraction <= 1)) {
            throw new IllegalArgumentException("marginFraction must be in (0, 1], got " + marginFraction);
        }
        if (passes < 1 || passes > MAX_PASSES) {
            throw new IllegalArgumentException("passes must be in [1, " + MAX_PASSES + "], got " + passes);
        }
        if (answer == null) {
            throw new IllegalArgumentException("answer must be one of [PAPER, POOLED], got null");
        }
    }

    /** {@return the settings measured on the benchmark tables (docs/SPECIFICATION.md §15)} */
    public static TableSettings defaults() {
        return new TableSettings(DEFAULT_PRECISION_RANGE, DEFAULT_NEIGHBORHOOD_MULTIPLIER, DEFAULT_MARGIN_FRACTION,
                DEFAULT_PASSES, DEFAULT_ANSWER);
    }

    /**
     * {@return these settings with that precision range}
     *
     * @param rho ρ in (0, 1]
     */
    public TableSettings withPrecisionRange(double rho) {
        return new TableSettings(rho, neighborhoodMultiplier, marginFraction, passes, answer);
    }

    /**
     * {@return these settings with that neighbourhood multiplier}
     *
     * @param kN k_N, finite and &ge; 0
     */
    public TableSettings withNeighborhoodMultiplier(double kN) {
        return new TableSettings(precisionRange, kN, marginFraction, passes, answer);
    }

    /**
     * {@return these settings with that error margin fraction}
     *
     * @param fraction in (0, 1]
     */
    public TableSettings withMarginFraction(double fraction) {
        return new TableSettings(precisionRange, neighborhoodMultiplier, fraction, passes, answer);
    }

    /**
     * {@return these settings with that number of passes}
     *
     * @param count in [1, {@value #MAX_PASSES}]
     */
    public TableSettings withPasses(int count) {
        return new TableSettings(precisionRange, neighborhoodMultiplier, marginFraction, count, answer);
    }

    /**
     * {@return these settings with that answer}
     *
     * @param mode how predictions are answered
     */
    public TableSettings withAnswer(AnswerMode mode) {
        return new TableSettings(precisionRange, neighborhoodMultiplier, marginFraction, passes, mode);
    }

    /**
     * The learner's configuration for a table: n inputs and m outputs, every input's range fixed to
     * its column's range in the training table (a constant column to its value ± 0.5), the spread
     * of the artificial situations in those units, every output's margin {@code marginFraction} of
     * its column's span (1 for a constant output), and these settings' ρ, k_N and answer.
     *
     * @param task a table task holding its training table
     * @param seed the learner's seed
     * @return the configuration
     * @throws IllegalStateException if the task holds no training table or it has no row
     */
    public LearnerConfig config(TableTask task, long seed) {
        Objects.requireNonNull(task, "task");
        ColumnRanges inputs = ColumnRanges.of(task, task.columns().inputs());
        ColumnRanges outputs = ColumnRanges.of(task, task.columns().outputs());
        int n = inputs.count();
        int m = outputs.count();
        double[] min = new double[n];
        double[] max = new double[n];
        for (int i = 0; i < n; i++) {
            double span = inputs.span(i);
            min[i] = span > 0 ? inputs.min(i) : inputs.min(i) - 0.5;
            max[i] = span > 0 ? inputs.max(i) : inputs.max(i) + 0.5;
        }
        double[] margins = new double[m];
        for (int k = 0; k < m; k++) {
            double span = outputs.span(k);
            margins[k] = span > 0 ? marginFraction * span : 1;
        }
        return LearnerConfig.builder().perceptions(n).outputs(m).errorMargins(margins).precisionRange(precisionRange)
                .neighborhoodMultiplier(neighborhoodMultiplier).perceptionRanges(min, max)
                .artificialSpread(ArtificialSpread.SPANS).answer(answer).seed(seed).build();
    }

    /**
     * Where the configuration of {@link #config(TableTask, long)} cannot be unit-free for this table:
     * a constant input (its range is then taken as its value ± 0.5, in its own units), a constant
     * output (its margin is then 1), or a column whose values lie more than
     * {@value #OFFSET_WARNING} times its span from 0 (the doubles there are too coarse for the
     * learner's boxes). One line each, naming the column.
     *
     * @param task a table task holding its training table
     * @return the warnings, empty when there is none
     * @throws IllegalStateException if the task holds no training table or it has no row
     */
    public static List<String> warnings(TableTask task) {
        Objects.requireNonNull(task, "task");
        List<String> out = new ArrayList<>();
        warn(ColumnRanges.of(task, task.columns().inputs()), task.columns().inputs(), "input", out);
        warn(ColumnRanges.of(task, task.columns().outputs()), task.columns().outputs(), "output", out);
        return out;
    }

    private static void warn(ColumnRanges ranges, List<String> names, String kind, List<String> out) {
        for (int i = 0; i < ranges.count(); i++) {
            double span = ranges.span(i);
            double far = Math.max(Math.abs(ranges.min(i)), Math.abs(ranges.max(i)));
            if (!(span > 0)) {
                out.add(String.format(Locale.ROOT, "%s column %s is constant (%s): its scale is taken as 1 in its own"
                        + " units", kind, names.get(i), ranges.min(i)));
            } else if (far > OFFSET_WARNING * span) {
                out.add(String.format(Locale.ROOT, "%s column %s lies %.3g spans from 0 (values up to %s, span %s):"
                        + " doubles are too coarse there for the learner's boxes; subtract an offset first",
                        kind, names.get(i), far / span, far, span));
            }
        }
    }

    /** The smallest and largest value of some columns over a task's training table. */
    private record ColumnRanges(double[] min, double[] max) {

        static ColumnRanges of(TableTask task, List<String> names) {
            DataTable table = task.training().orElseThrow(() -> new IllegalStateException(
                    "this table task holds no training table: give it one with withTraining"));
            if (table.rowCount() == 0) {
                throw new IllegalStateException("the training table " + table.source() + " has no row");
            }
            double[] min = new double[names.size()];
            double[] max = new double[names.size()];
            for (int c = 0; c < names.size(); c++) {
                int column = table.columnIndex(names.get(c));
                double lo = Double.POSITIVE_INFINITY;
                double hi = Double.NEGATIVE_INFINITY;
                for (int r = 0; r < table.rowCount(); r++) {
                    double v = table.value(r, column);
                    lo = Math.min(lo, v);
                    hi = Math.max(hi, v);
                }
                min[c] = lo;
                max[c] = hi;
            }
            return new ColumnRanges(min, max);
        }

        int count() {
            return min.length;
        }

        double min(int i) {
            return min[i];
        }

        double max(int i) {
            return max[i];
        }

        double span(int i) {
            return max[i] - min[i];
        }
    }
}
