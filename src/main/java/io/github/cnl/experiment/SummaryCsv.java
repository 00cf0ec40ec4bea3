package io.github.cnl.experiment;

import io.github.cnl.persist.AtomicFile;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The file {@code summary.csv}: the cell columns, {@code episodes}, then {@code <metric>_mean} and
 * {@code <metric>_std} for every {@link EpisodeMetric}; one line per cell, sorted by cell.
 */
public final class SummaryCsv {

    /** The file's name in an output directory. */
    public static final String FILE_NAME = "summary.csv";

    /** The columns, in order. */
    public static final List<String> COLUMNS = columns();

    /** The header line. */
    public static final String HEADER = String.join(",", COLUMNS);

    private SummaryCsv() {
    }

    private static List<String> columns() {
        List<String> columns = new ArrayList<>(GridCell.COLUMNS);
        columns.add("episodes");
        for (EpisodeMetric metric : EpisodeMetric.values()) {
            columns.add(metric.column() + "_mean");
            columns.add(metric.column() + "_std");
        }
        return List.copyOf(columns);
    }

    /**
     * One summary as a CSV line.
     *
     * @param summary the summary
     * @return the line, without terminator
     */
    public static String toCsvLine(CellSummary summary) {
        List<String> fields = new ArrayList<>(summary.cell().csvFields());
        fields.add(Integer.toString(summary.episodes()));
        for (MeanStd m : summary.metrics()) {
            fields.add(Double.toString(m.mean()));
            fields.add(Double.toString(m.std()));
        }
        return String.join(",", fields);
    }

    /**
     * Writes the file at once (temporary file, then rename), sorted by cell.
     *
     * @param file the file
     * @param summaries the summaries, one per cell
     * @throws IOException if the file cannot be written
     */
    public static void write(Path file, List<CellSummary> summaries) throws IOException {
        StringBuilder text = new StringBuilder(HEADER).append('\n');
        summaries.stream().sorted((a, b) -> a.cell().compareTo(b.cell()))
                .forEach(s -> text.append(toCsvLine(s)).append('\n'));
        AtomicFile.writeString(file, text.toString());
    }
}
