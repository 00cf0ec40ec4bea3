package io.github.cnl.experiment;

import java.util.Objects;

/**
 * One named result column of an episode: a count (written as an integer) or a real number
 * (written by {@link Double#toString(double)}), the most it can be, and whether it is a wall time,
 * which differs from run to run and is left out when two results are compared. Every value, of a
 * row just measured or of one read back from a file, is finite, at least 0 and at most its
 * {@code max}: a value no episode can give (an edited file's NaN, -7 or 1e308) is refused, so
 * that a summary never holds NaN or an infinite deviation. A metric that only some episodes
 * measure (the solve rates in millimetres, for a robot's chain only) is {@code optional}: an
 * episode that does not measure it gives NaN, written as an empty field, and summaries are
 * over the episodes that measured it.
 *
 * @param name the column's name: lower case letters, digits and underscores
 * @param kind how its values are written
 * @param wallTime whether it measures time, so that equal episodes may differ in it
 * @param max the largest value an episode can give
 * @param optional whether an episode may leave it unmeasured (NaN, an empty field)
 */
public record Metric(String name, Kind kind, boolean wallTime, double max, boolean optional) {

    /** The most a count can be: every whole number up to it is a double. */
    public static final double MAX_COUNT = 0x1p53;

    /**
     * The most a real result can be: no value the learner takes or gives exceeds it
     * ({@link io.github.cnl.core.ContextLearner#MAX_MAGNITUDE}), so the mean and the deviation of
     * any number of rows stay finite.
     */
    public static final double MAX_REAL = io.github.cnl.core.ContextLearner.MAX_MAGNITUDE;

    /** How a metric's values are written. */
    public enum Kind {
        /** A whole number, written as a {@code long}. */
        COUNT,
        /** A real number, written by {@link Double#toString(double)}. */
        REAL
    }

    /**
     * Checks the name and the bound.
     *
     * @param name the column's name: lower case letters, digits and underscores
     * @param kind how its values are written
     * @param wallTime whether it measures time
     * @param max the largest value an episode can give, finite and &gt; 0
     * @param optional whether an episode may leave it unmeasured
     * @throws IllegalArgumentException if the name is malformed or the bound not positive
     */
    public Metric {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(kind, "kind");
        if (!name.matches("[a-z][a-z0-9_]*")) {
            throw new IllegalArgumentException("metric name must be lower case letters, digits and underscores,"
                    + " starting with a letter, got '" + name + "'");
        }
        if (!(max > 0) || Double.isInfinite(max)) {
            throw new IllegalArgumentException("metric " + name + " needs a finite bound > 0, got " + max);
        }
    }

    /**
     * {@return a count that is not a time, up to {@link #MAX_COUNT}}
     *
     * @param name the name
     */
    public static Metric count(String name) {
        return new Metric(name, Kind.COUNT, false, MAX_COUNT, false);
    }

    /**
     * {@return a real number that is not a time, up to {@link #MAX_REAL}}
     *
     * @param name the name
     */
    public static Metric real(String name) {
        return new Metric(name, Kind.REAL, false, MAX_REAL, false);
    }

    /**
     * A goal error as a fraction of the reach diameter 2L: every goal and every point an arm
     * reaches lie within its reach, so no such error exceeds 1.
     *
     * @param name the name
     * @return a real number in [0, 1] that is not a time
     */
    public static Metric fraction(String name) {
        return new Metric(name, Kind.REAL, false, 1, false);
    }

    /**
     * {@return a wall time in seconds or milliseconds, a real number up to {@link #MAX_REAL}}
     *
     * @param name the name
     */
    public static Metric wallTime(String name) {
        return new Metric(name, Kind.REAL, true, MAX_REAL, false);
    }

    /**
     * {@return this metric, left unmeasured (NaN, an empty field) by the episodes it does not concern}
     */
    public Metric optionally() {
        return new Metric(name, kind, wallTime, max, true);
    }

    /**
     * {@return its text in a CSV file: empty for an optional metric left unmeasured}
     *
     * @param value a value of this metric
     */
    public String format(double value) {
        if (optional && Double.isNaN(value)) {
            return "";
        }
        return kind == Kind.COUNT ? Long.toString((long) value) : Double.toString(value);
    }

    /**
     * Reads a value written by {@link #format(double)}.
     *
     * @param field the text
     * @return the value
     * @throws IllegalArgumentException naming the column if the text is not of its kind
     */
    public double parse(String field) {
        if (optional && field.isEmpty()) {
            return Double.NaN;
        }
        String[] f = {field};
        return kind == Kind.COUNT ? Csv.parseLong(f, 0, name) : Csv.parseDouble(f, 0, name);
    }

    /**
     * {@return the value if it fits this metric}
     *
     * @param value a value
     * @throws IllegalArgumentException if it is not finite, below 0 or above {@link #max()}, or a
     *     count is not a whole number
     */
    double check(double value) {
        if (optional && Double.isNaN(value)) {
            return value;
        }
        if (kind == Kind.COUNT && value != Math.rint(value)) {
            throw new IllegalArgumentException(name + " must be a whole number, got " + value);
        }
        if (!(value >= 0 && value <= max)) {
            throw new IllegalArgumentException(name + " must be in [0, " + format(max) + "], got " + value);
        }
        return value;
    }
}
