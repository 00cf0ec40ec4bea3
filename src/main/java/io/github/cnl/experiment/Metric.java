package io.github.cnl.experiment;

import java.util.Objects;

/**
 * One named result column of an experience: a count (written as an integer) or a real number
 * (written by {@link Double#toString(double)}), and whether it is a wall time, which differs from
 * run to run and is left out when two results are compared.
 *
 * @param name the column's name: lower case letters, digits and underscores
 * @param kind how its values are written
 * @param wallTime whether it measures time, so that equal experiences may differ in it
 */
record Metric(String name, Kind kind, boolean wallTime) {

    /** How a metric's values are written. */
    enum Kind {
        /** A whole number, written as a {@code long}. */
        COUNT,
        /** A real number, written by {@link Double#toString(double)}. */
        REAL
    }

    /**
     * Checks the name.
     *
     * @param name the column's name: lower case letters, digits and underscores
     * @param kind how its values are written
     * @param wallTime whether it measures time
     * @throws IllegalArgumentException if the name is malformed
     */
    public Metric {
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(kind, "kind");
        if (!name.matches("[a-z][a-z0-9_]*")) {
            throw new IllegalArgumentException("metric name must be lower case letters, digits and underscores,"
                    + " starting with a letter, got '" + name + "'");
        }
    }

    /**
     * @param name the name
     * @return a count that is not a time
     */
    public static Metric count(String name) {
        return new Metric(name, Kind.COUNT, false);
    }

    /**
     * @param name the name
     * @return a real number that is not a time
     */
    public static Metric real(String name) {
        return new Metric(name, Kind.REAL, false);
    }

    /**
     * @param name the name
     * @return a wall time, a real number
     */
    public static Metric wallTime(String name) {
        return new Metric(name, Kind.REAL, true);
    }

    /**
     * @param value a value of this metric
     * @return its text in a CSV file
     */
    public String format(double value) {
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
        String[] f = {field};
        return kind == Kind.COUNT ? Csv.parseLong(f, 0, name) : Csv.parseDouble(f, 0, name);
    }

    /**
     * @param value a value
     * @return the value if it fits this metric
     * @throws IllegalArgumentException if a count is not a whole number of at most 2^53
     */
    double check(double value) {
        if (kind == Kind.COUNT && (value != Math.rint(value) || Math.abs(value) > 0x1p53)) {
            throw new IllegalArgumentException(name + " must be a whole number, got " + value);
        }
        return value;
    }
}
