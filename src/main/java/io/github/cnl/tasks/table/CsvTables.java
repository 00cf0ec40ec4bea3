package io.github.cnl.tasks.table;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileSystemException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Objects;
import java.util.regex.Pattern;

/**
 * Reads a {@link DataTable} from comma-separated text: a header line of column names, then one
 * line of numbers per row, as many cells as names. Cells and names are trimmed of spaces and of
 * one pair of surrounding double quotes; blank lines are skipped; a byte-order mark is ignored.
 * A number is written in decimal, with an optional sign, fraction and exponent ({@code -1.5e3});
 * NaN and infinities are refused. The first problem met is reported as an
 * {@link InvalidTableException} naming the source, the line (counted from 1, the header included)
 * and the column.
 */
public final class CsvTables {

    private static final Pattern NUMBER = Pattern.compile("[+-]?(\\d+(\\.\\d*)?|\\.\\d+)([eE][+-]?\\d+)?");
    private static final Pattern NON_FINITE = Pattern.compile("[+-]?(nan|inf|infinity)");

    private CsvTables() {
    }

    /**
     * @param file a CSV file, in UTF-8
     * @return its table, whose source is the file's path
     * @throws InvalidTableException if the file is empty or malformed
     * @throws IOException if the file cannot be read or is a directory
     */
    public static DataTable read(Path file) throws IOException {
        Objects.requireNonNull(file, "file");
        if (Files.isDirectory(file)) {
            throw new FileSystemException(file.toString(), null, "is a directory, not a file");
        }
        try (BufferedReader in = Files.newBufferedReader(file, StandardCharsets.UTF_8)) {
            return read(in, file.toString());
        }
    }

    /**
     * @param text comma-separated text (read to its end, not closed)
     * @param source a name for messages, say the file's
     * @return its table
     * @throws InvalidTableException if the text is empty or malformed
     * @throws IOException if reading fails
     */
    public static DataTable read(Reader text, String source) throws IOException {
        Objects.requireNonNull(text, "text");
        Objects.requireNonNull(source, "source");
        BufferedReader in = text instanceof BufferedReader b ? b : new BufferedReader(text);
        String line;
        int lineNumber = 0;
        List<String> header = null;
        List<double[]> rows = new ArrayList<>();
        while ((line = in.readLine()) != null) {
            lineNumber++;
            if (lineNumber == 1 && !line.isEmpty() && line.charAt(0) == '\uFEFF') {
                line = line.substring(1);
            }
            if (line.isBlank()) {
                continue;
            }
            String[] cells = line.split(",", -1);
            if (header == null) {
                header = new ArrayList<>(cells.length);
                for (String c : cells) {
                    header.add(unquote(c));
                }
                checkHeader(source, lineNumber, header);
                continue;
            }
            if (cells.length != header.size()) {
                throw new InvalidTableException(source + " line " + lineNumber + ": " + cells.length + " cell"
                        + (cells.length == 1 ? "" : "s") + ", but the header names " + header.size() + " columns");
            }
            double[] row = new double[cells.length];
            for (int j = 0; j < cells.length; j++) {
                row[j] = number(unquote(cells[j]), source, lineNumber, header.get(j));
            }
            rows.add(row);
        }
        if (header == null) {
            throw new InvalidTableException(source + " is empty: a table needs a header line naming its columns,"
                    + " then rows of numbers");
        }
        if (rows.isEmpty()) {
            throw new InvalidTableException(source + " has a header but no row of numbers");
        }
        return DataTable.trusted(source, header, rows);
    }

    /**
     * Writes a table as comma-separated text that {@link #read(Reader, String)} reads back to the
     * same numbers: the header, then one line per row, each number as {@link Double#toString(double)}
     * gives it (which parses back to the same bits); lines end with {@code \n}.
     *
     * @param table the table
     * @return its text
     */
    public static String format(DataTable table) {
        Objects.requireNonNull(table, "table");
        StringBuilder b = new StringBuilder();
        b.append(String.join(",", table.columns())).append('\n');
        int columns = table.columns().size();
        for (int i = 0; i < table.rowCount(); i++) {
            for (int j = 0; j < columns; j++) {
                if (j > 0) {
                    b.append(',');
                }
                b.append(table.value(i, j));
            }
            b.append('\n');
        }
        return b.toString();
    }

    private static void checkHeader(String source, int lineNumber, List<String> header) {
        for (int j = 0; j < header.size(); j++) {
            if (header.get(j).isEmpty()) {
                throw new InvalidTableException(source + " line " + lineNumber + ": column " + (j + 1)
                        + " of the header has no name");
            }
            for (int k = 0; k < j; k++) {
                if (header.get(k).equals(header.get(j))) {
                    throw new InvalidTableException(source + " line " + lineNumber + ": column name \""
                            + header.get(j) + "\" appears twice in the header (columns " + (k + 1) + " and "
                            + (j + 1) + ")");
                }
            }
        }
    }

    private static double number(String cell, String source, int line, String column) {
        String where = source + " line " + line + ", column \"" + column + "\": ";
        if (cell.isEmpty()) {
            throw new InvalidTableException(where + "the cell is empty; every cell must hold a number");
        }
        if (NON_FINITE.matcher(cell.toLowerCase(Locale.ROOT)).matches()) {
            throw new InvalidTableException(where + cell + " is not a finite number");
        }
        if (!NUMBER.matcher(cell).matches()) {
            throw new InvalidTableException(where + "\"" + cell + "\" is not a number");
        }
        double v = Double.parseDouble(cell);
        if (!Double.isFinite(v)) {
            throw new InvalidTableException(where + cell + " is too large for a double");
        }
        return v;
    }

    private static String unquote(String cell) {
        String s = cell.strip();
        if (s.length() >= 2 && s.charAt(0) == '"' && s.charAt(s.length() - 1) == '"') {
            s = s.substring(1, s.length() - 1).strip();
        }
        return s;
    }
}
