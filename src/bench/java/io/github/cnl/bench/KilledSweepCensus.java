package io.github.cnl.bench;

import io.github.cnl.core.SeededRandom;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;

/**
 * Section 3 of the {@link TrustCensus}: the packaged command line run as a child process, killed
 * with SIGKILL ({@link Process#destroyForcibly()}) and resumed each time into the same output
 * directory until it completes: each run is killed once its rows file has grown by a row, after a
 * seeded random delay of up to the unkilled run's time per row (so every kill falls in the middle
 * of the work, and the run progresses); its rows file is then compared with that of
 * an unkilled run, the wall-time columns (names ending in {@code _s} or {@code _ms}) left out. Rows
 * are matched by their identity (every column up to {@code seed}). At the first kill from the middle on that finds a row, the harness
 * also appends half a row without its newline, as a write cut off by the kill would leave it, so
 * that the resume's repair of a torn last row is exercised (and counted from what it says) even if
 * no kill happens to tear one. "rows by last kill" counts the rows the file held after the last
 * kill (the final, unkilled resume writes the rest).
 */
final class KilledSweepCensus {

    /** What one killed-and-resumed run gave. */
    record Result(String label, int kills, int resumes, int tornInjected, int tornRepaired,
            int rowsUnderKills, int referenceRows,
            int rows, int lost, int duplicated, int different, int extra, int exitCode, double referenceSeconds,
            List<String> notes) {
    }

    private final Path jar;
    private final Path dir;

    /**
     * @param jar the packaged command line
     * @param dir a scratch directory
     */
    KilledSweepCensus(Path jar, Path dir) {
        this.jar = jar;
        this.dir = dir;
    }

    /**
     * @param label a name for the run
     * @param args the command and its options, without {@code --out}
     * @param rowsFile the rows file's name in the output directory
     * @param kills how many kills at most
     * @param seed the seed of the kill times
     */
    Result run(String label, List<String> args, String rowsFile, int kills, long seed)
            throws IOException, InterruptedException {
        Path reference = dir.resolve(label + "-reference");
        Path killed = dir.resolve(label + "-killed");
        BadInputCensus.deleteTree(reference);
        BadInputCensus.deleteTree(killed);
        long t0 = System.nanoTime();
        Process ref = start(args, reference, dir.resolve(label + "-reference.err"));
        int refCode = ref.waitFor();
        double total = (System.nanoTime() - t0) / 1e9;
        if (refCode != 0) {
            throw new IllegalStateException(label + ": the unkilled run exited " + refCode + ": "
                    + Files.readString(dir.resolve(label + "-reference.err")));
        }
        double startup = startupSeconds();
        int referenceLines = lineCount(reference.resolve(rowsFile));
        double rowSeconds = Math.max(0.05, (total - startup) / Math.max(1, referenceLines - 1));
        SeededRandom random = new SeededRandom(seed);
        int done = 0;
        int resumes = 0;
        int torn = 0;
        int injected = 0;
        int rowsUnderKills = 0;
        int exit = -1;
        List<String> notes = new ArrayList<>();
        while (true) {
            Path err = dir.resolve(label + "-killed-" + resumes + ".err");
            Process p = start(args, killed, err);
            if (done < kills) {
                int before = Math.max(0, rowsUnderKills);
                while (p.isAlive() && lineCount(killed.resolve(rowsFile)) - 1 <= before) {
                    Thread.sleep(5);
                }
                double delay = random.nextDouble() * rowSeconds;
                if (p.waitFor((long) (delay * 1000), TimeUnit.MILLISECONDS)) {
                    exit = p.exitValue();
                    break;
                }
                p.destroyForcibly().waitFor();
                done++;
                if (injected == 0 && done >= kills / 2 && tearLastRow(killed.resolve(rowsFile))) {
                    injected++;
                }
                rowsUnderKills = lineCount(killed.resolve(rowsFile)) - 1;
            } else {
                exit = p.waitFor();
            }
            resumes++;
            for (String line : Files.readAllLines(err, StandardCharsets.UTF_8)) {
                if (line.contains("repaired")) {
                    torn++;
                    if (notes.size() < 3) {
                        notes.add(line.strip());
                    }
                }
            }
            if (exit >= 0) {
                break;
            }
        }
        Path lastErr = dir.resolve(label + "-killed-" + resumes + ".err");
        if (Files.exists(lastErr)) {
            for (String line : Files.readAllLines(lastErr, StandardCharsets.UTF_8)) {
                if (line.contains("repaired")) {
                    torn++;
                }
            }
        }
        Map<String, String> refRows = rows(reference.resolve(rowsFile));
        List<String[]> killedRows = rowList(killed.resolve(rowsFile));
        Map<String, Integer> seen = new HashMap<>();
        int duplicated = 0;
        int different = 0;
        int extra = 0;
        for (String[] kv : killedRows) {
            int n = seen.merge(kv[0], 1, Integer::sum);
            if (n > 1) {
                duplicated++;
            } else if (!refRows.containsKey(kv[0])) {
                extra++;
            } else if (!refRows.get(kv[0]).equals(kv[1])) {
                different++;
            }
        }
        int lost = 0;
        for (String key : refRows.keySet()) {
            if (!seen.containsKey(key)) {
                lost++;
            }
        }
        return new Result(label, done, resumes, injected, torn, Math.max(0, rowsUnderKills),
                refRows.size(), killedRows.size(), lost, duplicated,
                different, extra, exit, total, notes);
    }

    private static int lineCount(Path file) throws IOException {
        return Files.exists(file) ? Files.readAllLines(file, StandardCharsets.UTF_8).size() : 0;
    }

    /**
     * Appends the first half of the last row, without its newline, as a write cut off by a kill
     * would leave it.
     *
     * @return whether the file had a row to tear
     */
    private static boolean tearLastRow(Path file) throws IOException {
        if (!Files.exists(file)) {
            return false;
        }
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        if (lines.size() < 2) {
            return false;
        }
        String last = lines.get(lines.size() - 1);
        Files.writeString(file, last.substring(0, last.length() / 2), StandardCharsets.UTF_8,
                java.nio.file.StandardOpenOption.APPEND);
        return true;
    }

    private Process start(List<String> args, Path out, Path err) throws IOException {
        List<String> command = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-jar", jar.toString()));
        command.addAll(args);
        command.addAll(List.of("--out", out.toString()));
        return new ProcessBuilder(command).redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .redirectError(err.toFile()).start();
    }

    /** The wall time of a JVM that starts the command line and prints its version. */
    private double startupSeconds() throws IOException, InterruptedException {
        long t0 = System.nanoTime();
        Process p = new ProcessBuilder(Path.of(System.getProperty("java.home"), "bin", "java").toString(), "-jar",
                jar.toString(), "--version").redirectErrorStream(true).redirectOutput(ProcessBuilder.Redirect.DISCARD)
                .start();
        p.waitFor();
        return (System.nanoTime() - t0) / 1e9;
    }

    private static Map<String, String> rows(Path file) throws IOException {
        Map<String, String> m = new HashMap<>();
        for (String[] kv : rowList(file)) {
            m.put(kv[0], kv[1]);
        }
        return m;
    }

    /** Each row as {identity, the other columns but the wall times}. */
    private static List<String[]> rowList(Path file) throws IOException {
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        String[] header = lines.get(0).split(",", -1);
        int seedColumn = List.of(header).indexOf("seed");
        List<String[]> rows = new ArrayList<>();
        for (String line : lines.subList(1, lines.size())) {
            String[] cells = line.split(",", -1);
            StringBuilder key = new StringBuilder();
            StringBuilder value = new StringBuilder();
            for (int j = 0; j < header.length; j++) {
                String cell = j < cells.length ? cells[j] : "<missing>";
                if (j <= seedColumn) {
                    key.append(cell).append(',');
                } else if (!header[j].endsWith("_s") && !header[j].endsWith("_ms")) {
                    value.append(cell).append(',');
                }
            }
            if (cells.length != header.length) {
                value.append("<").append(cells.length).append(" cells>");
            }
            rows.add(new String[] {key.toString(), value.toString()});
        }
        return rows;
    }

    /** Prints the section's table. */
    static void print(List<Result> results, Consumer<String> out) {
        out.accept(String.format(Locale.ROOT, "  %-8s %5s %16s %18s %8s %6s %5s %5s %5s %5s %5s %4s", "run", "kills",
                "torn made/fixed", "rows by last kill", "ref rows", "rows", "lost", "dup", "diff", "extra", "exit", "ref s"));
        for (Result r : results) {
            out.accept(String.format(Locale.ROOT, "  %-8s %5d %16s %18d %8d %6d %5d %5d %5d %5d %5d %4.0f", r.label(),
                    r.kills(), r.tornInjected() + "/" + r.tornRepaired(),
                    r.rowsUnderKills(), r.referenceRows(), r.rows(), r.lost(),
                    r.duplicated(), r.different(), r.extra(), r.exitCode(), r.referenceSeconds()));
            for (String n : r.notes()) {
                out.accept("    resume said: " + n);
            }
            if (r.lost() + r.duplicated() + r.different() + r.extra() > 0 || r.exitCode() != 0) {
                out.accept("  FINDING " + r.label() + ": rows lost, duplicated, different or extra, or a failed exit");
            }
        }
    }
}
