package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.Collection;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;

/**
 * One line of {@code summary.csv}: a cell's number of episodes and the mean and sample standard
 * deviation of every {@link EpisodeMetric} over them.
 *
 * @param cell the configuration
 * @param episodes how many experiences were averaged
 * @param metrics one entry per {@link EpisodeMetric}, in its order
 */
public record CellSummary(GridCell cell, int episodes, List<MeanStd> metrics) {

    /**
     * Validates and copies.
     *
     * @param cell the configuration
     * @param episodes how many experiences were averaged
     * @param metrics one entry per {@link EpisodeMetric}, in its order
     * @throws IllegalArgumentException if episodes &lt; 1 or metrics does not hold one entry per metric
     */
    public CellSummary {
        Objects.requireNonNull(cell, "cell");
        if (episodes < 1) {
            throw new IllegalArgumentException("episodes must be >= 1, got " + episodes);
        }
        metrics = List.copyOf(metrics);
        if (metrics.size() != EpisodeMetric.values().length) {
            throw new IllegalArgumentException("metrics must hold " + EpisodeMetric.values().length
                    + " entries, got " + metrics.size());
        }
    }

    /**
     * @param metric a metric
     * @return its mean and standard deviation
     */
    public MeanStd metric(EpisodeMetric metric) {
        return metrics.get(metric.ordinal());
    }

    /**
     * Summarises one cell.
     *
     * @param cell the cell
     * @param rows its rows, at least one
     * @return the summary
     * @throws IllegalArgumentException if rows is empty or holds another cell's row
     */
    public static CellSummary of(GridCell cell, List<EpisodeRow> rows) {
        for (EpisodeRow row : rows) {
            if (!row.cell().equals(cell)) {
                throw new IllegalArgumentException("row of " + row.cell() + " in the summary of " + cell);
            }
        }
        List<MeanStd> metrics = new ArrayList<>();
        for (EpisodeMetric metric : EpisodeMetric.values()) {
            metrics.add(MeanStd.of(rows.stream().mapToDouble(metric::of).toArray()));
        }
        return new CellSummary(cell, rows.size(), metrics);
    }

    /**
     * Summarises rows cell by cell.
     *
     * @param rows rows of any cells
     * @return one summary per cell present, sorted by cell
     */
    public static List<CellSummary> byCell(Collection<EpisodeRow> rows) {
        Map<GridCell, List<EpisodeRow>> groups = new TreeMap<>();
        for (EpisodeRow row : rows) {
            groups.computeIfAbsent(row.cell(), c -> new ArrayList<>()).add(row);
        }
        List<CellSummary> summaries = new ArrayList<>();
        groups.forEach((cell, group) -> summaries.add(of(cell, group)));
        return List.copyOf(summaries);
    }
}
