package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Objects;
import java.util.Set;
import java.util.function.UnaryOperator;

/**
 * The shape of a study's results: its name, the file its rows go to, the axes written as columns
 * (in column and sort order), the axes fixed for a whole plan (settings, recorded in the plan file
 * but not in the rows), the metrics and the provenance columns. A row is the column axes,
 * {@code episode}, {@code seed}, the metrics, then the provenance columns (the settings and derived
 * values that say how it was made).
 *
 * @param name the study's name, as in plan files, e.g. {@code sweep}
 * @param rowsFile the rows file's name, e.g. {@code episodes.csv}
 * @param columns the axes written in each row, at least one
 * @param settings the axes with one value per plan, not written in rows
 * @param metrics the result columns, at least one
 * @param canonical the cell of the study that a cell of a grid's product stands for, or null if
 *     it stands for none (a method that does not execute has one row, at 0 attempts, whatever
 *     attempt counts the grid lists; one that executes has none at 0)
 * @param provenance the columns after the metrics: settings (each a setting of this schema) and
 *     derived values
 */
public record Schema(String name, String rowsFile, List<Axis<?>> columns, List<Axis<?>> settings,
        List<Metric> metrics, UnaryOperator<Cell> canonical, List<Provenance> provenance) {

    /** Every cell of a grid's product stands for itself. */
    public static final UnaryOperator<Cell> EVERY_CELL = c -> c;

    /** The column after the axes: the episode's number within its cell, from 0. */
    public static final String EPISODE = "episode";
    /** The column after the episode: the episode's seed. */
    public static final String SEED = "seed";

    /**
     * Copies the lists and checks that every name is distinct.
     *
     * @param name the study's name, as in plan files, e.g. {@code sweep}
     * @param rowsFile the rows file's name, e.g. {@code episodes.csv}
     * @param columns the axes written in each row, at least one
     * @param settings the axes with one value per plan, not written in rows
     * @param metrics the result columns, at least one
     * @param canonical the cell of the study a cell of a grid's product stands for, or null
     * @param provenance the columns after the metrics
     * @throws IllegalArgumentException if a list that needs one is empty, two names repeat or a
     *     provenance column writes an axis that is not a setting
     */
    public Schema {
        Objects.requireNonNull(canonical, "canonical");
        provenance = List.copyOf(provenance);
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(rowsFile, "rowsFile");
        columns = List.copyOf(columns);
        settings = List.copyOf(settings);
        metrics = List.copyOf(metrics);
        if (columns.isEmpty() || metrics.isEmpty()) {
            throw new IllegalArgumentException("a schema needs at least one column axis and one metric");
        }
        Set<String> names = new HashSet<>(List.of(EPISODE, SEED));
        for (Axis<?> a : axes(columns, settings)) {
            if (!names.add(a.name())) {
                throw new IllegalArgumentException("name " + a.name() + " used twice in schema " + name);
            }
        }
        for (Metric m : metrics) {
            if (!names.add(m.name())) {
                throw new IllegalArgumentException("name " + m.name() + " used twice in schema " + name);
            }
        }
        for (Provenance p : provenance) {
            if (p.setting() != null ? !settings.contains(p.setting()) : !names.add(p.name())) {
                throw new IllegalArgumentException("provenance column " + p.name() + " of schema " + name
                        + " is neither one of its settings nor a new name");
            }
        }
    }

    /**
     * A schema without provenance columns.
     *
     * @param name the study's name, as in plan files, e.g. {@code sweep}
     * @param rowsFile the rows file's name, e.g. {@code episodes.csv}
     * @param columns the axes written in each row, at least one
     * @param settings the axes with one value per plan, not written in rows
     * @param metrics the result columns, at least one
     * @param canonical the cell of the study a cell of a grid's product stands for, or null
     * @throws IllegalArgumentException if a list that needs one is empty or two names repeat
     */
    public Schema(String name, String rowsFile, List<Axis<?>> columns, List<Axis<?>> settings, List<Metric> metrics,
            UnaryOperator<Cell> canonical) {
        this(name, rowsFile, columns, settings, metrics, canonical, List.of());
    }

    /**
     * A schema that admits every cell of a grid's product.
     *
     * @param name the study's name, as in plan files, e.g. {@code sweep}
     * @param rowsFile the rows file's name, e.g. {@code episodes.csv}
     * @param columns the axes written in each row, at least one
     * @param settings the axes with one value per plan, not written in rows
     * @param metrics the result columns, at least one
     * @throws IllegalArgumentException if a list that needs one is empty or two names repeat
     */
    public Schema(String name, String rowsFile, List<Axis<?>> columns, List<Axis<?>> settings, List<Metric> metrics) {
        this(name, rowsFile, columns, settings, metrics, EVERY_CELL);
    }

    private static List<Axis<?>> axes(List<Axis<?>> columns, List<Axis<?>> settings) {
        List<Axis<?>> all = new ArrayList<>(columns);
        all.addAll(settings);
        return all;
    }

    /** {@return the column axes, then the settings: the order of a {@link Cell}'s values} */
    public List<Axis<?>> axes() {
        return axes(columns, settings);
    }

    /**
     * {@return its position in {@link #axes()}}
     *
     * @param axisName an axis name
     * @throws IllegalArgumentException if the schema has no such axis
     */
    public int indexOf(String axisName) {
        List<Axis<?>> all = axes();
        for (int i = 0; i < all.size(); i++) {
            if (all.get(i).name().equals(axisName)) {
                return i;
            }
        }
        throw new IllegalArgumentException("study " + name + " has no axis " + axisName);
    }

    /** {@return every column of the rows file, in order} */
    public List<String> header() {
        List<String> h = new ArrayList<>();
        columns.forEach(a -> h.add(a.name()));
        h.add(EPISODE);
        h.add(SEED);
        metrics.forEach(m -> h.add(m.name()));
        provenance.forEach(p -> h.add(p.name()));
        return List.copyOf(h);
    }

    /** {@return the header line of the rows file} */
    public String headerLine() {
        return String.join(",", header());
    }

    /** {@return how many trailing metrics are wall times, all of them last} */
    public int wallTimeColumns() {
        int n = 0;
        for (int i = metrics.size() - 1; i >= 0 && metrics.get(i).wallTime(); i--) {
            n++;
        }
        return n;
    }
}
