package io.github.cnl.cli;

import io.github.cnl.core.SeededRandom;
import io.github.cnl.tasks.table.DataTable;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Seeded partitions of a table's rows: a held-out part ({@code learn --test-fraction}) and folds
 * ({@code learn --tune}). The rows are drawn by a Fisher-Yates shuffle from
 * {@code SeededRandom(SeededRandom.derive(seed, stream))}; every part keeps the rows in the
 * table's order. The same table, fraction and seed give the same parts.
 */
final class HeldOutRows {

    /** The stream, derived from the learn seed, of the rows held out by {@code --test-fraction}. */
    static final long TEST_STREAM = 11;
    /** The stream, derived from the learn seed, of the folds of {@code --tune}. */
    static final long TUNE_STREAM = 12;

    /**
     * A table cut in two.
     *
     * @param kept the rows learnt
     * @param heldOut the rows held out
     */
    record Split(DataTable kept, DataTable heldOut) {
    }

    private HeldOutRows() {
    }

    /**
     * @param rows the number of rows
     * @param fraction the fraction to hold out
     * @return how many rows that holds out: {@code round(fraction * rows)}
     */
    static int count(int rows, double fraction) {
        return (int) Math.round(fraction * rows);
    }

    /**
     * @param table the rows
     * @param count how many to hold out, in [1, rows − 1]
     * @param seed the learn seed
     * @param stream the stream derived from it
     * @return the rows kept and the rows held out
     */
    static Split split(DataTable table, int count, long seed, long stream) {
        int rows = table.rowCount();
        if (count < 1 || count >= rows) {
            throw new IllegalArgumentException("count must be in [1, " + (rows - 1) + "], got " + count);
        }
        int[] order = permutation(rows, seed, stream);
        boolean[] out = new boolean[rows];
        for (int i = 0; i < count; i++) {
            out[order[i]] = true;
        }
        List<double[]> kept = new ArrayList<>(rows - count);
        List<double[]> held = new ArrayList<>(count);
        for (int i = 0; i < rows; i++) {
            (out[i] ? held : kept).add(table.row(i));
        }
        return new Split(DataTable.of(table.source(), table.columns(), kept),
                DataTable.of(table.source() + " (held out)", table.columns(), held));
    }

    /**
     * @param table the rows, at least {@code k}
     * @param k the number of folds, at least 2
     * @param seed the learn seed
     * @param stream the stream derived from it
     * @return k splits: the i-th holds out the i-th fold and keeps the others
     */
    static List<Split> folds(DataTable table, int k, long seed, long stream) {
        int rows = table.rowCount();
        if (k < 2 || k > rows) {
            throw new IllegalArgumentException("k must be in [2, " + rows + "], got " + k);
        }
        int[] order = permutation(rows, seed, stream);
        int[] fold = new int[rows];
        for (int i = 0; i < rows; i++) {
            fold[order[i]] = (int) ((long) i * k / rows);
        }
        List<Split> splits = new ArrayList<>(k);
        for (int f = 0; f < k; f++) {
            List<double[]> kept = new ArrayList<>();
            List<double[]> held = new ArrayList<>();
            for (int i = 0; i < rows; i++) {
                (fold[i] == f ? held : kept).add(table.row(i));
            }
            splits.add(new Split(DataTable.of(table.source(), table.columns(), kept),
                    DataTable.of(table.source() + " (fold " + (f + 1) + ")", table.columns(), held)));
        }
        return splits;
    }

    private static int[] permutation(int rows, long seed, long stream) {
        SeededRandom rng = new SeededRandom(SeededRandom.derive(seed, stream));
        int[] order = new int[rows];
        Arrays.setAll(order, i -> i);
        for (int i = rows - 1; i > 0; i--) {
            int j = rng.nextInt(i + 1);
            int t = order[i];
            order[i] = order[j];
            order[j] = t;
        }
        return order;
    }
}
