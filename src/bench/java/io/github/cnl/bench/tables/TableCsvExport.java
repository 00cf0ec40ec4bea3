package io.github.cnl.bench.tables;

import java.io.IOException;
import java.io.Writer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * Writes the benchmark tables as CSV files, so that the command line ({@code cnl learn --tune},
 * {@code cnl score}) can be run on exactly the rows {@link TableBenchmark} scores: for each table,
 * {@code NAME-train.csv} (the training rows) and {@code NAME-test.csv} (the held-out rows with the
 * noiseless truth), with a header of the table's input and output names.
 *
 * <pre>
 * mvn -o -q test-compile exec:java -Dexec.mainClass=io.github.cnl.bench.tables.TableCsvExport \
 *     -Dexec.classpathScope=test -Dexec.args="DIR" [-Dtables.seeds=1] [-Dtables.names=smooth,...]
 * </pre>
 */
public final class TableCsvExport {

    private TableCsvExport() {
    }

    /**
     * @param args the directory to write into (it must exist)
     * @throws IOException if a file cannot be written
     */
    public static void main(String[] args) throws IOException {
        if (args.length != 1 || !Files.isDirectory(Path.of(args[0]))) {
            throw new IllegalArgumentException("give one existing directory to write the tables into");
        }
        Path dir = Path.of(args[0]);
        long seed = Long.parseLong(System.getProperty("tables.seeds", "1"));
        for (String name : System.getProperty("tables.names", String.join(",", BenchTables.names())).split(",")) {
            BenchTable table = BenchTables.of(name, seed);
            write(dir.resolve(name + "-train.csv"), table, table.train());
            write(dir.resolve(name + "-test.csv"), table, table.test());
            System.out.println(name + ": " + String.join(",", table.inputs()) + " -> "
                    + String.join(",", table.outputs()));
        }
    }

    private static void write(Path file, BenchTable table, double[][] rows) throws IOException {
        List<String> header = new ArrayList<>(table.inputs());
        header.addAll(table.outputs());
        try (Writer w = Files.newBufferedWriter(file)) {
            w.write(String.join(",", header));
            w.write('\n');
            for (double[] row : rows) {
                StringBuilder line = new StringBuilder();
                for (int i = 0; i < row.length; i++) {
                    if (i > 0) {
                        line.append(',');
                    }
                    line.append(row[i]);
                }
                w.write(line.append('\n').toString());
            }
        }
    }
}
