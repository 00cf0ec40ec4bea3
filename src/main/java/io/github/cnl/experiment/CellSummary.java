package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;

/**
 * One line of {@code summary.csv}: a cell's number of episodes and the mean and sample standard
 * deviation of every metric of its schema over them.
 *
 * @param cell the configuration
 * @param episodes how many episodes were averaged
 * @param metrics one entry per metric of the cell's schema, in its order
 */
public record CellSummary(Cell cell, int episodes, List<MeanStd> metrics) {

    /**
     * Validates and copies.
     *
     * @param cell the configuration
     * @param episodes how many episodes were averaged
     * @param metrics one entry per metric of the cell's schema, in its order
     * @throws IllegalArgumentException if episodes &lt; 1 or metrics does not hold one entry per metric
     */
    public CellSummary {
        Objects.requireNonNull(cell, "cell");
        if (episodes < 1) {
            throw new IllegalArgumentException("episodes must be >= 1, got " + episodes);
        }
        metrics = List.copyOf(metrics);
        int expected = cell.schema().metrics().size();
        if (metrics.size() != expected) {
            throw new IllegalArgumentException("metrics must hold " + expected + " entries, got " + metrics.size());
        }
    }

    /**
     * {@return its mean and standard deviation}
     *
     * @param metric a metric name of the schema
     * @throws IllegalArgumentException if the schema has no such metric
     */
    public MeanStd metric(String metric) {
        List<Metric> all = cell.schema().metrics();
        for (int i = 0; i < all.size(); i++) {
            if (all.get(i).name().equals(metric)) {
                return metrics.get(i);
            }
        }
        throw new IllegalArgumentException("study " + cell.schema().name() + " has no metric " + metric);
    }

    /**
     * Summarises one cell.
     *
     * @param cell the cell
     * @param rows its rows, at least one
     * @return the summary
     * @throws IllegalArgumentException if rows is empty or holds another cell's row
     */
    public static CellSummary of(Cell cell, List<Row> rows) {
        for (Row row : rows) {
            if (!row.cell().equals(cell)) {
                throw new IllegalArgumentException("row of " + row.cell() + " in the summary of " + cell);
            }
        }
        List<MeanStd> metrics = new ArrayList<>();
        for (int i = 0; i < cell.schema().metrics().size(); i++) {
            int m = i;
            metrics.add(MeanStd.ofMeasured(rows.stream().mapToDouble(r -> r.values().get(m)).toArray()));
        }
        return new CellSummary(cell, rows.size(), metrics);
    }

    /**
     * Summarises rows cell by cell.
     *
     * @param rows rows of any cells
     * @return one summary per cell present, sorted by cell
     */
    public static List<CellSummary> byCell(Collection<Row> rows) {
        Map<Cell, List<Row>> groups = new TreeMap<>();
        for (Row row : rows) {
            groups.computeIfAbsent(row.cell(), c -> new ArrayList<>()).add(row);
        }
        List<CellSummary> summaries = new ArrayList<>();
        groups.forEach((cell, group) -> summaries.add(of(cell, group)));
        return List.copyOf(summaries);
    }
}
