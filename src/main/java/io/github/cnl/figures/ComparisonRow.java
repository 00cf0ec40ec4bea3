package io.github.cnl.figures;

import io.github.cnl.experiment.CsvTable;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.TreeSet;

/**
 * One row of a comparison's {@code compare.csv} as its figures read it, by header name.
 *
 * @param method the method's code name, e.g. {@code closed-loop}
 * @param joints the number of joints
 * @param attempts executions per goal: 0 for the methods that do not execute (and for a file
 *     without an {@code attempts} column), k &ge; 1 for the closed loop after k attempts
 * @param train the learning situations, or 0 for a file without a {@code train} column
 * @param errorPercent the episode's mean goal error, in % of the reach diameter
 * @param solved1mm the episode's share of goals solved within 1 mm, in [0, 1], or NaN when it
 *     was not measured (an arm in length units: an empty field, or a file without a
 *     {@code solved_1mm} column)
 */
public record ComparisonRow(String method, double joints, int attempts, double train, double errorPercent,
        double solved1mm) {

    /** The learning situations of the paper's protocol, drawn by default when a file holds several. */
    static final double DEFAULT_TRAIN = 1000;

    /** The columns every comparison figure needs. */
    static final List<String> REQUIRED = List.of("method", "joints", "episode", "mean_error");

    /** The optional column of the share of goals solved within 1 mm (a robot's chain only). */
    static final String SOLVED_1MM = "solved_1mm";

    /**
     * {@return its rows, in file order}
     *
     * @param table a comparison's rows
     * @throws IllegalArgumentException if a required column is missing, there is no row, a field
     *     that must be a number is not, or a non-empty {@code solved_1mm} is not a share in [0, 1]
     *     (the message names the column and the line)
     */
    public static List<ComparisonRow> read(CsvTable table) {
        Objects.requireNonNull(table, "table");
        table.require(REQUIRED);
        if (table.size() == 0) {
            throw new IllegalArgumentException(table.name() + " has no row to draw");
        }
        boolean withAttempts = table.has("attempts");
        boolean withTrain = table.has("train");
        boolean withSolved = table.has(SOLVED_1MM);
        List<ComparisonRow> rows = new ArrayList<>(table.size());
        for (int r = 0; r < table.size(); r++) {
            rows.add(new ComparisonRow(table.text(r, "method"), table.number(r, "joints"),
                    withAttempts ? (int) table.number(r, "attempts") : 0, withTrain ? table.number(r, "train") : 0,
                    100 * table.number(r, "mean_error"), withSolved ? share(table, r, SOLVED_1MM) : Double.NaN));
        }
        return List.copyOf(rows);
    }

    /**
     * @return the field as a share in [0, 1], or NaN when it is empty
     * @throws IllegalArgumentException naming the column and the line if it is neither
     */
    private static double share(CsvTable table, int row, String column) {
        if (table.text(row, column).isBlank()) {
            return Double.NaN;
        }
        double value = table.number(row, column);
        if (!(value >= 0 && value <= 1)) {
            throw new IllegalArgumentException(table.name() + " line " + table.line(row) + ", column " + column
                    + ": expected a share in [0, 1] or an empty field, got '" + table.text(row, column) + "'");
        }
        return value;
    }

    /**
     * {@return the rows whose share of goals solved within 1 mm was measured, in order}
     *
     * @param rows rows of a comparison
     */
    public static List<ComparisonRow> measured(List<ComparisonRow> rows) {
        return rows.stream().filter(r -> !Double.isNaN(r.solved1mm())).toList();
    }

    /**
     * {@return their distinct learning-situation counts, increasing}
     *
     * @param rows rows of a comparison
     */
    public static List<Double> trains(List<ComparisonRow> rows) {
        TreeSet<Double> values = new TreeSet<>();
        rows.forEach(r -> values.add(r.train()));
        return List.copyOf(values);
    }

    /**
     * {@return the learning situations the figures other than the data-efficiency one are drawn at:
     *     {@value #DEFAULT_TRAIN} when the rows hold it, the largest count otherwise}
     *
     * @param rows rows of a comparison, at least one
     */
    public static double shownTrain(List<ComparisonRow> rows) {
        List<Double> trains = trains(rows);
        return trains.contains(DEFAULT_TRAIN) ? DEFAULT_TRAIN : trains.get(trains.size() - 1);
    }

    /**
     * {@return the rows of that count, in order}
     *
     * @param rows rows of a comparison
     * @param train a learning-situation count
     */
    public static List<ComparisonRow> at(List<ComparisonRow> rows, double train) {
        return rows.stream().filter(r -> r.train() == train).toList();
    }

    /**
     * {@return the distinct attempt counts k &ge; 1 of the rows of methods that execute, increasing}
     *
     * @param rows rows of a comparison
     */
    public static List<Integer> attemptCounts(List<ComparisonRow> rows) {
        TreeSet<Integer> values = new TreeSet<>();
        rows.stream().filter(r -> r.attempts() > 0).forEach(r -> values.add(r.attempts()));
        return List.copyOf(values);
    }

    /**
     * {@return their distinct joint counts, increasing}
     *
     * @param rows rows of a comparison
     */
    public static List<Double> joints(List<ComparisonRow> rows) {
        TreeSet<Double> values = new TreeSet<>();
        rows.forEach(r -> values.add(r.joints()));
        return List.copyOf(values);
    }
}
