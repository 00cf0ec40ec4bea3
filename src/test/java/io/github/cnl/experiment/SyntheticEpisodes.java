package io.github.cnl.experiment;

import io.github.cnl.core.SeededRandom;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/** Writes small episodes.csv files with the schema of the experiment package, for tests. */
public final class SyntheticEpisodes {

    public static final List<String> HEADER = List.of("joints", "arm_length", "precision", "neighborhood",
            "error_margin", "endogenous_weight", "train", "exploit", "goals", "episode", "seed", "mean_error",
            "median_error", "std_error", "contexts", "endogenous_kept", "endogenous_proposed", "mean_neighborhood",
            "created", "destroyed", "extensions", "good", "bad", "failed_fits", "learning_s", "exploitation_s");

    private SyntheticEpisodes() {
    }

    /**
     * Writes a sweep over the given grid with plausible outcomes.
     *
     * @param file the file to write
     * @param joints joints values
     * @param precisions precision values
     * @param neighborhoods k_N values
     * @param episodes episodes per cell
     * @param reversedColumns whether to write the columns in reverse order
     */
    public static void write(Path file, int[] joints, double[] precisions, int[] neighborhoods, int episodes,
            boolean reversedColumns) throws IOException {
        SeededRandom rng = new SeededRandom(7);
        List<List<String>> rows = new ArrayList<>();
        for (int n : joints) {
            for (double rho : precisions) {
                for (int k : neighborhoods) {
                    for (int e = 0; e < episodes; e++) {
                        double error = 0.02 + 0.002 * n * Math.exp(-0.1 * k) + 0.3 * rho + 0.004 * rng.nextDouble();
                        long kept = Math.round(k * 400.0 / n + rng.nextInt(20));
                        double neighborhood = k * 3.0 / Math.sqrt(n) + rng.nextDouble();
                        rows.add(List.of(Integer.toString(n), "50.0", Double.toString(rho), Double.toString(k),
                                "1.0", "0.1", "1000", "200", "area", Integer.toString(e),
                                Long.toString(SeededRandom.derive(1, n, k, e)), Double.toString(error),
                                Double.toString(error * 0.9), Double.toString(error / 2), "900",
                                Long.toString(kept), Long.toString(kept * 2), Double.toString(neighborhood),
                                "950", "50", "10", "500", "400", "0", "1.5", "0.01"));
                    }
                }
            }
        }
        writeRows(file, HEADER, rows, reversedColumns);
    }

    /** Writes a header and rows, optionally with the column order reversed. */
    public static void writeRows(Path file, List<String> header, List<List<String>> rows, boolean reversed) throws IOException {
        StringBuilder out = new StringBuilder();
        out.append(line(header, reversed));
        for (List<String> row : rows) {
            out.append(line(row, reversed));
        }
        Files.writeString(file, out.toString(), StandardCharsets.UTF_8);
    }

    private static String line(List<String> fields, boolean reversed) {
        List<String> f = new ArrayList<>(fields);
        if (reversed) {
            java.util.Collections.reverse(f);
        }
        return String.join(",", f) + "\n";
    }

    /** @return the whole paper grid's axes, with few episodes */
    public static int[] paperJoints() {
        return new int[] {2, 3, 6, 10, 20, 30};
    }

    /** @return k_N 0, 2, ..., 16 */
    public static int[] paperNeighborhoods() {
        return new int[] {0, 2, 4, 6, 8, 10, 12, 14, 16};
    }
}
