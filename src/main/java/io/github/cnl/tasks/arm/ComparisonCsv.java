package io.github.cnl.tasks.arm;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Objects;

/**
 * Writes {@code compare.csv}: one row per {@link ComparisonResult}, in the given order, numbers
 * printed with {@link Double#toString} and {@link Long#toString} so that they read back exactly.
 */
public final class ComparisonCsv {

    /** The header line. */
    public static final String HEADER =
            "method,joints,episode,seed,mean_error,median_error,std_error,train_s,query_ms";

    private ComparisonCsv() {
    }

    /**
     * @param result a row
     * @return its CSV line, without line break
     */
    public static String line(ComparisonResult result) {
        Objects.requireNonNull(result, "result");
        return String.join(",", result.method(), Integer.toString(result.joints()),
                Integer.toString(result.episode()), Long.toString(result.seed()),
                Double.toString(result.meanError()), Double.toString(result.medianError()),
                Double.toString(result.stdError()), Double.toString(result.trainSeconds()),
                Double.toString(result.queryMillis()));
    }

    /**
     * Writes the header and the rows, replacing the file.
     *
     * @param results the rows, in the order to write
     * @param file the file
     * @throws IOException if the file cannot be written
     */
    public static void write(List<ComparisonResult> results, Path file) throws IOException {
        Objects.requireNonNull(results, "results");
        Objects.requireNonNull(file, "file");
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.UTF_8)) {
            w.write(HEADER);
            w.write('\n');
            for (ComparisonResult r : results) {
                w.write(line(r));
                w.write('\n');
            }
        }
    }
}
