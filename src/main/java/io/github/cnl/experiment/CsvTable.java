package io.github.cnl.experiment;

import java.io.BufferedReader;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * A comma-separated table read whole, with a header line; fields are reached by column name, so
 * the column order of the file does not matter. No quoting: the project's CSV files hold numbers
 * and plain words only.
 */
public final class CsvTable {

    private final String name;
    private final Map<String, Integer> columns;
    private final List<String[]> rows;
    private final List<Integer> lineNumbers;

    private CsvTable(String name, Map<String, Integer> columns, List<String[]> rows, List<Integer> lineNumbers) {
        this.name = name;
        this.columns = columns;
        this.rows = rows;
        this.lineNumbers = lineNumbers;
    }

    /**
     * Reads a table.
     *
     * @param file the CSV file
     * @return the table
     * @throws IllegalArgumentException if the file does not exist, is empty, repeats a column name
     *     or has a row whose number of fields differs from the header's
     * @throws IOException if the file cannot be read
     */
    public static CsvTable read(Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        if (!Files.isRegularFile(file)) {
            throw new IllegalArgumentException("CSV file does not exist: " + file);
        }
        String name = String.valueOf(file.getFileName());
        try (BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            String headerLine = in.readLine();
            if (headerLine == null || headerLine.isBlank()) {
                throw new IllegalArgumentException(name + " is empty: expected a header line");
            }
            String[] header = split(headerLine);
            Map<String, Integer> columns = new LinkedHashMap<>();
            for (int i = 0; i < header.length; i++) {
                if (header[i].isEmpty()) {
                    throw new IllegalArgumentException(name + " header: column " + (i + 1) + " has no name");
                }
                if (columns.put(header[i], i) != null) {
                    throw new IllegalArgumentException(name + " header: column '" + header[i] + "' appears twice");
                }
            }
            List<String[]> rows = new ArrayList<>();
            List<Integer> lineNumbers = new ArrayList<>();
            int lineNumber = 1;
            for (String line = in.readLine(); line != null; line = in.readLine()) {
                lineNumber++;
                if (line.isBlank()) {
                    continue;
                }
                String[] fields = split(line);
                if (fields.length != header.length) {
                    throw new IllegalArgumentException(name + " line " + lineNumber + ": expected "
                            + header.length + " fields as in the header, got " + fields.length);
                }
                rows.add(fields);
                lineNumbers.add(lineNumber);
            }
            return new CsvTable(name, columns, rows, lineNumbers);
        }
    }

    private static String[] split(String line) {
        String[] fields = line.split(",", -1);
        for (int i = 0; i < fields.length; i++) {
            fields[i] = fields[i].strip();
        }
        return fields;
    }

    /** {@return the file name, for messages} */
    public String name() {
        return name;
    }

    /** {@return the number of data rows} */
    public int size() {
        return rows.size();
    }

    /**
     * {@return the row's line number in the file (the header is line 1)}
     *
     * @param row a row index in [0, size())
     */
    public int line(int row) {
        return lineNumbers.get(row);
    }

    /** {@return the header's column names, in file order} */
    public List<String> columns() {
        return List.copyOf(columns.keySet());
    }

    /**
     * {@return whether the header has it}
     *
     * @param column a column name
     */
    public boolean has(String column) {
        return columns.containsKey(column);
    }

    /**
     * Checks that the header has every required column.
     *
     * @param required column names
     * @throws IllegalArgumentException naming the missing columns if the header lacks any
     */
    public void require(Collection<String> required) {
        List<String> missing = required.stream().filter(c -> !columns.containsKey(c)).toList();
        if (!missing.isEmpty()) {
            throw new IllegalArgumentException(name + " lacks column(s) " + missing + "; its header has "
                    + columns.keySet());
        }
    }

    /**
     * {@return the field as written}
     *
     * @param row a row index in [0, size())
     * @param column a column of the header
     */
    public String text(int row, String column) {
        Integer index = columns.get(column);
        if (index == null) {
            throw new IllegalArgumentException(name + " has no column '" + column + "'; its header has "
                    + columns.keySet());
        }
        return rows.get(row)[index];
    }

    /**
     * {@return the field parsed as a double}
     *
     * @param row a row index in [0, size())
     * @param column a numeric column of the header
     * @throws IllegalArgumentException naming line and column if the field is not a number
     */
    public double number(int row, String column) {
        String text = text(row, column);
        try {
            return Double.parseDouble(text);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(name + " line " + line(row) + ", column " + column
                    + ": expected a number, got '" + text + "'", e);
        }
    }
}
