package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.List;

/** A plain-text table: right-aligned columns, two spaces apart, a rule under the header. */
public final class TextTable {

    private final List<String> header;
    private final List<List<String>> rows = new ArrayList<>();

    /**
     * An empty table with the given header.
     *
     * @param header the columns' names
     */
    public TextTable(List<String> header) {
        this.header = List.copyOf(header);
    }

    /**
     * Adds a row.
     *
     * @param row one cell per column
     * @return this table
     * @throws IllegalArgumentException if the row has not one cell per column
     */
    public TextTable add(List<String> row) {
        if (row.size() != header.size()) {
            throw new IllegalArgumentException("row must have " + header.size() + " cells, got " + row.size());
        }
        rows.add(List.copyOf(row));
        return this;
    }

    /** {@return the table as text, one line per row after the header and its rule} */
    public String render() {
        int[] width = new int[header.size()];
        for (int c = 0; c < width.length; c++) {
            width[c] = header.get(c).length();
            for (List<String> row : rows) {
                width[c] = Math.max(width[c], row.get(c).length());
            }
        }
        StringBuilder b = new StringBuilder();
        line(b, header, width);
        int total = 0;
        for (int w : width) {
            total += w;
        }
        b.append("-".repeat(total + 2 * (width.length - 1))).append('\n');
        for (List<String> row : rows) {
            line(b, row, width);
        }
        return b.toString();
    }

    private static void line(StringBuilder b, List<String> cells, int[] width) {
        for (int c = 0; c < width.length; c++) {
            String cell = cells.get(c);
            b.append(c == 0 ? "" : "  ").append(" ".repeat(width[c] - cell.length())).append(cell);
        }
        b.append('\n');
    }
}
