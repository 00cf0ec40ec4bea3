package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * One line of a study's rows file: an episode's cell, episode, seed and metric values, in the
 * order of its {@link Schema}. Numbers are written so that they read back exactly.
 *
 * @param cell the configuration
 * @param episode the episode number within the cell, from 0
 * @param seed the episode's seed
 * @param values one value per metric of the schema, in its order
 */
public record Row(Cell cell, int episode, long seed, List<Double> values) {

    /**
     * Validates the row.
     *
     * @param cell the configuration
     * @param episode the episode number within the cell, from 0
     * @param seed the episode's seed
     * @param values one value per metric of the schema, in its order
     * @throws IllegalArgumentException if episode is negative, a value is missing or a count is
     *         not a whole number
     */
    public Row {
        Objects.requireNonNull(cell, "cell");
        if (episode < 0) {
            throw new IllegalArgumentException("episode must be >= 0, got " + episode);
        }
        values = List.copyOf(values);
        List<Metric> metrics = cell.schema().metrics();
        if (values.size() != metrics.size()) {
            throw new IllegalArgumentException("a row of " + cell.schema().name() + " needs " + metrics.size()
                    + " values, got " + values.size());
        }
        for (int i = 0; i < values.size(); i++) {
            metrics.get(i).check(values.get(i));
        }
    }

    /**
     * The row of a finished episode.
     *
     * @param planned the episode as planned
     * @param measures what it measured: exactly the schema's metrics
     * @return the row
     * @throws IllegalArgumentException if a metric is missing or one is not the schema's
     */
    public static Row of(PlannedEpisode planned, Measures measures) {
        List<Metric> metrics = planned.cell().schema().metrics();
        if (measures.values().size() != metrics.size()) {
            throw new IllegalArgumentException("expected the metrics " + names(metrics) + ", got "
                    + measures.values().keySet());
        }
        List<Double> values = new ArrayList<>();
        for (Metric m : metrics) {
            values.add(measures.get(m.name()));
        }
        return new Row(planned.cell(), planned.episode(), planned.seed(), values);
    }

    private static List<String> names(List<Metric> metrics) {
        return metrics.stream().map(Metric::name).toList();
    }

    /** {@return the cell and episode} */
    public EpisodeKey key() {
        return new EpisodeKey(cell, episode);
    }

    /**
     * {@return its value in this row}
     *
     * @param metric a metric name of the schema
     * @throws IllegalArgumentException if the schema has no such metric
     */
    public double get(String metric) {
        List<Metric> metrics = cell.schema().metrics();
        for (int i = 0; i < metrics.size(); i++) {
            if (metrics.get(i).name().equals(metric)) {
                return values.get(i);
            }
        }
        throw new IllegalArgumentException("study " + cell.schema().name() + " has no metric " + metric);
    }

    /**
     * Whether two rows hold the same episode with the same outcome, wall times aside.
     *
     * @param other another row
     * @return true if every column but the wall times is equal
     */
    public boolean sameOutcome(Row other) {
        if (!key().equals(other.key()) || seed != other.seed) {
            return false;
        }
        List<Metric> metrics = cell.schema().metrics();
        for (int i = 0; i < metrics.size(); i++) {
            if (!metrics.get(i).wallTime()
                    && Double.doubleToLongBits(values.get(i)) != Double.doubleToLongBits(other.values.get(i))) {
                return false;
            }
        }
        return true;
    }

    /**
     * {@return the first column whose value differs, wall times aside, as {@code name a vs b}}
     *
     * @param other a row of the same episode
     */
    public String difference(Row other) {
        if (seed != other.seed) {
            return "seed " + seed + " vs " + other.seed;
        }
        List<Metric> metrics = cell.schema().metrics();
        for (int i = 0; i < metrics.size(); i++) {
            Metric m = metrics.get(i);
            if (!m.wallTime() && !m.format(values.get(i)).equals(m.format(other.values.get(i)))) {
                return m.name() + " " + m.format(values.get(i)) + " vs " + m.format(other.values.get(i));
            }
        }
        return "no column";
    }

    /** {@return the CSV line, without a line terminator} */
    public String toCsvLine() {
        List<String> f = new ArrayList<>(cell.csvFields());
        f.add(Integer.toString(episode));
        f.add(Long.toString(seed));
        List<Metric> metrics = cell.schema().metrics();
        for (int i = 0; i < metrics.size(); i++) {
            f.add(metrics.get(i).format(values.get(i)));
        }
        for (Provenance p : cell.schema().provenance()) {
            f.add(p.textOf(cell));
        }
        return String.join(",", f);
    }
}
