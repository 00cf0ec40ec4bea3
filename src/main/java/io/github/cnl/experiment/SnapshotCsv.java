package io.github.cnl.experiment;

import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerSnapshot;
import io.github.cnl.persist.AtomicFile;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A learner's contexts as CSV, one row per context, for plotting elsewhere:
 * {@code id,confidence,start_0,end_0,...,start_{n-1},end_{n-1},a_0,...,a_n}, where {@code start_i}
 * and {@code end_i} are the validity range on perception {@code i} and {@code a_0..a_n} the
 * coefficients of the local model {@code a_0 + sum a_i p_i}. Numbers are written with
 * {@link Double#toString(double)}, so {@link #read} gives back exactly the same values.
 */
final class SnapshotCsv {

    private SnapshotCsv() {
    }

    /**
     * @param dimension the number of perceptions, at least 0
     * @return the header columns for that dimension
     */
    public static List<String> header(int dimension) {
        if (dimension < 0) {
            throw new IllegalArgumentException("dimension must be >= 0, got " + dimension);
        }
        List<String> h = new ArrayList<>();
        h.add("id");
        h.add("confidence");
        for (int i = 0; i < dimension; i++) {
            h.add("start_" + i);
            h.add("end_" + i);
        }
        for (int i = 0; i <= dimension; i++) {
            h.add("a_" + i);
        }
        return List.copyOf(h);
    }

    /**
     * Writes the contexts atomically (a temporary file beside the target, then moved). A snapshot
     * without contexts gives the header {@code id,confidence} alone.
     *
     * @param snapshot the learner's snapshot; all contexts of one dimension
     * @param csv the file (parent folders are created; an existing file is replaced)
     * @return {@code csv}
     * @throws IllegalArgumentException if the contexts differ in dimension
     * @throws IOException if writing fails
     */
    public static Path write(LearnerSnapshot snapshot, Path csv) throws IOException {
        Objects.requireNonNull(snapshot, "snapshot");
        Objects.requireNonNull(csv, "csv");
        List<ContextSnapshot> contexts = snapshot.contexts();
        List<String> header = contexts.isEmpty() ? List.of("id", "confidence") : header(contexts.get(0).dimension());
        int dimension = contexts.isEmpty() ? 0 : contexts.get(0).dimension();
        for (ContextSnapshot c : contexts) {
            if (c.dimension() != dimension || c.coefficients().length != dimension + 1) {
                throw new IllegalArgumentException("every context must have " + dimension + " ranges and "
                        + (dimension + 1) + " coefficients; context " + c.id() + " has " + c.dimension()
                        + " and " + c.coefficients().length);
            }
        }
        Path target = csv.toAbsolutePath();
        Files.createDirectories(target.getParent());
        StringBuilder text = new StringBuilder(String.join(",", header)).append('\n');
        for (ContextSnapshot c : contexts) {
            text.append(row(c)).append('\n');
        }
        AtomicFile.writeString(target, text.toString());
        return csv;
    }

    private static String row(ContextSnapshot c) {
        StringBuilder s = new StringBuilder();
        s.append(c.id()).append(',').append(c.confidence());
        for (int i = 0; i < c.dimension(); i++) {
            s.append(',').append(Double.toString(c.start(i))).append(',').append(Double.toString(c.end(i)));
        }
        for (double a : c.coefficients()) {
            s.append(',').append(Double.toString(a));
        }
        return s.toString();
    }

    /**
     * Reads contexts written by {@link #write}; columns may come in any order.
     *
     * @param csv the file
     * @return the contexts, in file order
     * @throws IllegalArgumentException if the file does not exist, lacks a column, or has a field
     *     that is not a number (or not an integer for id and confidence)
     * @throws IOException if reading fails
     */
    public static List<ContextSnapshot> read(Path csv) throws IOException {
        CsvTable table = CsvTable.read(csv);
        table.require(List.of("id", "confidence"));
        int dimension = 0;
        while (table.has("start_" + dimension) || table.has("end_" + dimension)) {
            dimension++;
        }
        if (table.size() > 0) {
            table.require(header(dimension));
        }
        List<ContextSnapshot> contexts = new ArrayList<>(table.size());
        for (int row = 0; row < table.size(); row++) {
            double[] start = new double[dimension];
            double[] end = new double[dimension];
            double[] a = new double[dimension + 1];
            for (int i = 0; i < dimension; i++) {
                start[i] = table.number(row, "start_" + i);
                end[i] = table.number(row, "end_" + i);
            }
            for (int i = 0; i <= dimension; i++) {
                a[i] = table.number(row, "a_" + i);
            }
            long confidence = integer(table, row, "confidence");
            if (confidence != (int) confidence) {
                throw new IllegalArgumentException(table.name() + " line " + table.line(row)
                        + ", column confidence: expected an int, got " + confidence);
            }
            contexts.add(new ContextSnapshot(integer(table, row, "id"), start, end, (int) confidence, a));
        }
        return List.copyOf(contexts);
    }

    private static long integer(CsvTable table, int row, String column) {
        String text = table.text(row, column);
        try {
            return Long.parseLong(text);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(table.name() + " line " + table.line(row) + ", column " + column
                    + ": expected an integer, got '" + text + "'", e);
        }
    }
}
