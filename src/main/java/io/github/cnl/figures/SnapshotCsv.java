package io.github.cnl.figures;

import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerSnapshot;
import io.github.cnl.experiment.CsvTable;
import io.github.cnl.persist.AtomicFile;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

/**
 * A learner's contexts as CSV, one row per context, for plotting elsewhere:
 * {@code id,confidence,start_P,end_P,...,a_0,a_P,...} for perceptions named P (with their units,
 * e.g. {@code x_lu}, {@code theta1_crad}), where {@code start_P} and {@code end_P} are the validity
 * range on perception P and {@code a_0}, {@code a_P} the coefficients of the local model
 * {@code a_0 + sum a_P P}; without names the perceptions are numbered, {@code start_i}, {@code end_i}
 * and {@code a_0..a_n} ({@code a_(i+1)} for perception i). Numbers are written with
 * {@link Double#toString(double)}, so {@link #read} gives back exactly the same values.
 */
public final class SnapshotCsv {

    private SnapshotCsv() {
    }

    /**
     * {@return the header columns for that dimension, the perceptions numbered}
     *
     * @param dimension the number of perceptions, at least 0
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
     * {@return the header columns for those perceptions}
     *
     * @param names the perceptions' names with their units, e.g. {@code x_lu}, distinct, none a number
     * @throws IllegalArgumentException if a name repeats, is a number or holds a comma
     */
    public static List<String> header(List<String> names) {
        List<String> h = new ArrayList<>(List.of("id", "confidence"));
        for (String n : names) {
            if (n.isEmpty() || n.chars().allMatch(Character::isDigit) || n.contains(",")
                    || h.contains("start_" + n)) {
                throw new IllegalArgumentException("perception names must be distinct, not numbers and without"
                        + " comma, got " + names);
            }
            h.add("start_" + n);
            h.add("end_" + n);
        }
        h.add("a_0");
        names.forEach(n -> h.add("a_" + n));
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
        return write(snapshot, csv, null);
    }

    /**
     * Writes the contexts atomically, as {@link #write(LearnerSnapshot, Path)}, the perceptions named.
     *
     * @param snapshot the learner's snapshot; all contexts of {@code names.size()} perceptions
     * @param csv the file (parent folders are created; an existing file is replaced)
     * @param names the perceptions' names with their units ({@link #header(List)}), or null to number them
     * @return {@code csv}
     * @throws IllegalArgumentException if the contexts differ in dimension or from the names
     * @throws IOException if writing fails
     */
    public static Path write(LearnerSnapshot snapshot, Path csv, List<String> names) throws IOException {
        Objects.requireNonNull(snapshot, "snapshot");
        Objects.requireNonNull(csv, "csv");
        List<ContextSnapshot> contexts = snapshot.contexts();
        int dimension = names != null ? names.size() : contexts.isEmpty() ? 0 : contexts.get(0).dimension();
        List<String> header = names != null ? header(names)
                : contexts.isEmpty() ? List.of("id", "confidence") : header(dimension);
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
        List<String> names = new ArrayList<>();
        for (String column : table.columns()) {
            if (column.startsWith("start_")) {
                names.add(column.substring("start_".length()));
            }
        }
        int dimension = names.size();
        boolean numbered = names.stream().allMatch(n -> !n.isEmpty() && n.chars().allMatch(Character::isDigit));
        List<String> header = numbered ? header(dimension) : header(names);
        if (table.size() > 0 || !numbered) {
            table.require(header);
        }
        List<ContextSnapshot> contexts = new ArrayList<>(table.size());
        for (int row = 0; row < table.size(); row++) {
            double[] start = new double[dimension];
            double[] end = new double[dimension];
            double[] a = new double[dimension + 1];
            for (int i = 0; i < dimension; i++) {
                start[i] = table.number(row, header.get(2 + 2 * i));
                end[i] = table.number(row, header.get(3 + 2 * i));
            }
            for (int i = 0; i <= dimension; i++) {
                a[i] = table.number(row, header.get(2 + 2 * dimension + i));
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
