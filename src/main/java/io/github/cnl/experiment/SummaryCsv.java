package io.github.cnl.experiment;

import io.github.cnl.persist.AtomicFile;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * The file {@code summary.csv}: the column axes, {@code episodes}, then {@code <metric>_mean} and
 * {@code <metric>_std} for every metric; one line per cell, sorted by cell. It summarises every row
 * of the rows file beside it.
 */
public final class SummaryCsv implements ResultWriter {

    /** The file's name in an output directory. */
    public static final String FILE_NAME = "summary.csv";

    /** The summary writer. */
    public SummaryCsv() {
    }

    /**
     * {@return the summary's columns, in order}
     *
     * @param schema a schema
     */
    public static List<String> columns(Schema schema) {
        List<String> columns = new ArrayList<>();
        schema.columns().forEach(a -> columns.add(a.name()));
        columns.add("episodes");
        for (Metric metric : schema.metrics()) {
            columns.add(metric.name() + "_mean");
            columns.add(metric.name() + "_std");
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
            fields.add(Double.isNaN(m.mean()) ? "" : Double.toString(m.mean()));
            fields.add(Double.isNaN(m.std()) ? "" : Double.toString(m.std()));
        }
        return String.join(",", fields);
    }

    /** {@return {@value #FILE_NAME}} */
    @Override
    public String fileName() {
        return FILE_NAME;
    }

    /**
     * Writes the summary of every row at once (temporary file, then rename), sorted by cell.
     *
     * @param schema the rows' schema
     * @param rows every row of the rows file
     * @param file the file
     * @throws IOException if the file cannot be written
     */
    @Override
    public void write(Schema schema, List<Row> rows, Path file) throws IOException {
        StringBuilder text = new StringBuilder(String.join(",", columns(schema))).append('\n');
        for (CellSummary s : CellSummary.byCell(rows)) {
            text.append(toCsvLine(s)).append('\n');
        }
        AtomicFile.writeString(file, text.toString());
    }
}
