package io.github.cnl.experiment;

import java.util.ArrayList;
import java.util.Collections;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;

/**
 * The episodes of a sweep grouped into cells: one cell per distinct combination of the parameter
 * columns of {@code episodes.csv} that the file has. Each cell computes the mean and the sample
 * standard deviation of any numeric column over its episodes.
 */
public final class SweepCells {

    /** The parameter columns of episodes.csv, in the order cells are sorted by. */
    public static final List<String> CELL_COLUMNS = List.of("joints", "arm_length", "precision", "neighborhood",
            "error_margin", "endogenous_weight", "train", "exploit", "goals");

    /** Parameter columns that hold words rather than numbers. */
    static final Set<String> TEXT_COLUMNS = Set.of("goals");

    private SweepCells() {
    }

    /**
     * Groups a table's rows into cells.
     *
     * @param table episodes, one per row
     * @return the cells, sorted by their parameters (numbers numerically, words alphabetically)
     * @throws IllegalArgumentException if a numeric parameter field is not a number
     */
    public static List<Cell> of(CsvTable table) {
        List<String> keyColumns = CELL_COLUMNS.stream().filter(table::has).toList();
        Map<List<Object>, List<Integer>> groups = new LinkedHashMap<>();
        for (int row = 0; row < table.size(); row++) {
            List<Object> key = new ArrayList<>(keyColumns.size());
            for (String column : keyColumns) {
                key.add(TEXT_COLUMNS.contains(column) ? table.text(row, column) : table.number(row, column));
            }
            groups.computeIfAbsent(List.copyOf(key), k -> new ArrayList<>()).add(row);
        }
        List<Cell> cells = new ArrayList<>();
        groups.forEach((key, rows) -> {
            Map<String, Object> parameters = new LinkedHashMap<>();
            for (int i = 0; i < keyColumns.size(); i++) {
                parameters.put(keyColumns.get(i), key.get(i));
            }
            cells.add(new Cell(table, Collections.unmodifiableMap(parameters), List.copyOf(rows)));
        });
        cells.sort(Cell.ORDER);
        return List.copyOf(cells);
    }

    /** One cell of a sweep: its parameter values and its episodes. */
    public static final class Cell {

        static final Comparator<Cell> ORDER = (a, b) -> {
            for (String column : CELL_COLUMNS) {
                Object x = a.parameters.get(column);
                Object y = b.parameters.get(column);
                if (x == null || y == null) {
                    continue;
                }
                int c = x instanceof Double dx ? Double.compare(dx, (Double) y) : ((String) x).compareTo((String) y);
                if (c != 0) {
                    return c;
                }
            }
            return 0;
        };

        private final CsvTable table;
        private final Map<String, Object> parameters;
        private final List<Integer> rows;

        private Cell(CsvTable table, Map<String, Object> parameters, List<Integer> rows) {
            this.table = table;
            this.parameters = parameters;
            this.rows = rows;
        }

        /** {@return the parameter values by column: a Double, or a String for word columns} */
        public Map<String, Object> parameters() {
            return parameters;
        }

        /** {@return the number of episodes in the cell} */
        public int episodes() {
            return rows.size();
        }

        /**
         * {@return whether this cell's parameter in that column equals {@code value} (numbers within
         *     a relative 1e-9, words exactly); false if the column is not a parameter}
         *
         * @param column a column of the table
         * @param value the value to compare with
         */
        public boolean matches(String column, Object value) {
            Object mine = parameters.get(column);
            if (mine instanceof Double d && value instanceof Number n) {
                double v = n.doubleValue();
                return Math.abs(d - v) <= 1e-9 * Math.max(1, Math.max(Math.abs(d), Math.abs(v)));
            }
            return mine != null && mine.equals(value);
        }

        /**
         * {@return the mean of the column over the cell's episodes}
         *
         * @param column a numeric column
         */
        public double mean(String column) {
            return MeanStd.of(values(column)).mean();
        }

        /**
         * {@return the sample standard deviation of the column over the cell's episodes (0 for one)}
         *
         * @param column a numeric column
         */
        public double std(String column) {
            return MeanStd.of(values(column)).std();
        }

        private double[] values(String column) {
            double[] values = new double[rows.size()];
            for (int i = 0; i < values.length; i++) {
                values[i] = table.number(rows.get(i), column);
            }
            return values;
        }

        @Override
        public String toString() {
            return "Cell" + parameters + " x" + rows.size();
        }
    }
}
