package io.github.cnl.bench;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerConfig;
import io.github.cnl.core.SeededRandom;
import io.github.cnl.persist.InvalidLearnerFileException;
import io.github.cnl.persist.LearnerFile;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.Consumer;

/**
 * Section 2 of the {@link TrustCensus}: a saved learner file damaged in four ways (single-bit flips,
 * a digit replaced by another digit, truncations, a line deleted), each damaged file loaded through
 * {@link LearnerFile#load(Path)} as a user would. A damaged file must be refused with an
 * {@link InvalidLearnerFileException}, or, if it loads, load the same learner (damage that leaves the
 * content equal); one that loads a different learner, or fails with another exception, is a finding.
 * The approach is that of the unit test {@code LearnerFileDamageTest}, on a larger file and with the
 * counts printed.
 */
final class FileDamageCensus {

    /** The counts of one kind of damage. */
    static final class Tally {
        int tried;
        int refused;
        int loadedSame;
        int loadedDifferent;
        int otherException;
        final Map<String, Integer> reasons = new TreeMap<>();
        final List<String> examples = new ArrayList<>();
    }

    private final Path dir;
    private final int sample;

    /**
     * @param dir a scratch directory
     * @param sample the most damaged files of one kind (a seeded sample beyond)
     */
    FileDamageCensus(Path dir, int sample) {
        this.dir = dir;
        this.sample = sample;
    }

    /** @return the tallies by kind of damage, in the order tried */
    Map<String, Tally> run(long seed) throws IOException {
        ContextLearner learner = new ContextLearner(LearnerConfig.builder().perceptions(3).errorMargin(0.05)
                .neighborhoodMultiplier(4).seed(seed).build());
        SeededRandom r = new SeededRandom(seed + 1);
        for (int k = 0; k < 200; k++) {
            double[] p = {r.nextDouble(), r.nextDouble(), r.nextDouble()};
            learner.learn(p, Math.sin(3 * p[0]) + p[1] * p[2]);
        }
        Path goodFile = dir.resolve("damage-good.json");
        LearnerFile.save(learner, goodFile);
        byte[] good = Files.readAllBytes(goodFile);
        byte[] reference = state(LearnerFile.load(goodFile));
        goodBytes = good.length;
        Path probe = dir.resolve("damaged.json");
        SeededRandom pick = new SeededRandom(seed + 2);
        Map<String, Tally> tallies = new LinkedHashMap<>();

        List<long[]> flips = new ArrayList<>();
        for (int at = 0; at < good.length; at++) {
            for (int bit = 0; bit < 8; bit++) {
                flips.add(new long[] {at, bit});
            }
        }
        Tally t = new Tally();
        for (long[] f : sampled(flips, pick)) {
            byte[] b = good.clone();
            b[(int) f[0]] ^= (byte) (1 << f[1]);
            judge(b, probe, reference, t, "bit " + f[1] + " of byte " + f[0]);
        }
        tallies.put("single-bit flips", t);

        List<long[]> digits = new ArrayList<>();
        for (int at = 0; at < good.length; at++) {
            if (good[at] >= '0' && good[at] <= '9') {
                for (int d = '0'; d <= '9'; d++) {
                    if (d != good[at]) {
                        digits.add(new long[] {at, d});
                    }
                }
            }
        }
        t = new Tally();
        for (long[] d : sampled(digits, pick)) {
            byte[] b = good.clone();
            b[(int) d[0]] = (byte) d[1];
            judge(b, probe, reference, t, "digit at byte " + d[0] + " -> " + (char) d[1]);
        }
        tallies.put("digit -> other digit", t);

        t = new Tally();
        List<long[]> cuts = new ArrayList<>();
        for (int at = 0; at < good.length; at++) {
            cuts.add(new long[] {at});
        }
        for (long[] cut : sampled(cuts, pick, 200)) {
            judge(Arrays.copyOf(good, (int) cut[0]), probe, reference, t, "truncated to " + cut[0] + " bytes");
        }
        tallies.put("truncations", t);

        t = new Tally();
        List<int[]> lines = lineSpans(good);
        for (int[] line : lines) {
            byte[] b = new byte[good.length - (line[1] - line[0])];
            System.arraycopy(good, 0, b, 0, line[0]);
            System.arraycopy(good, line[1], b, line[0], good.length - line[1]);
            judge(b, probe, reference, t, "line at byte " + line[0] + " deleted");
        }
        tallies.put("line deletions", t);
        lineCount = lines.size();
        return tallies;
    }

    int goodBytes;
    int lineCount;

    private List<long[]> sampled(List<long[]> all, SeededRandom pick) {
        return sampled(all, pick, sample);
    }

    /** All of them if they are at most {@code limit}, else a seeded sample of {@code limit} (without repeats). */
    private static List<long[]> sampled(List<long[]> all, SeededRandom pick, int limit) {
        if (all.size() <= limit) {
            return all;
        }
        List<long[]> copy = new ArrayList<>(all);
        for (int i = 0; i < limit; i++) {
            int j = i + (int) Math.floor(pick.nextDouble() * (copy.size() - i));
            long[] tmp = copy.get(i);
            copy.set(i, copy.get(j));
            copy.set(j, tmp);
        }
        return copy.subList(0, limit);
    }

    /** The spans [start, end) of every line, its newline included. */
    private static List<int[]> lineSpans(byte[] b) {
        List<int[]> spans = new ArrayList<>();
        int start = 0;
        for (int i = 0; i < b.length; i++) {
            if (b[i] == '\n') {
                spans.add(new int[] {start, i + 1});
                start = i + 1;
            }
        }
        if (start < b.length) {
            spans.add(new int[] {start, b.length});
        }
        return spans;
    }

    private void judge(byte[] damaged, Path probe, byte[] reference, Tally t, String what) throws IOException {
        t.tried++;
        Files.write(probe, damaged);
        try {
            byte[] loaded = state(LearnerFile.load(probe));
            if (Arrays.equals(loaded, reference)) {
                t.loadedSame++;
            } else {
                t.loadedDifferent++;
                example(t, "LOADED A DIFFERENT LEARNER: " + what);
            }
        } catch (InvalidLearnerFileException e) {
            t.refused++;
            t.reasons.merge(e.reason().name(), 1, Integer::sum);
        } catch (IOException | RuntimeException e) {
            t.otherException++;
            example(t, e.getClass().getSimpleName() + " (not InvalidLearnerFileException): " + what + ": "
                    + e.getMessage());
        }
    }

    private static void example(Tally t, String s) {
        if (t.examples.size() < 5) {
            t.examples.add(s);
        }
    }

    private byte[] state(ContextLearner learner) throws IOException {
        Path file = dir.resolve("damage-state.json");
        LearnerFile.save(learner, file);
        return Files.readAllBytes(file);
    }

    /** Prints the section's table. */
    void print(Map<String, Tally> tallies, Consumer<String> out) {
        out.accept(String.format(Locale.ROOT, "  file: %d bytes, %d lines (3 perceptions, 200 situations)", goodBytes,
                lineCount));
        out.accept(String.format(Locale.ROOT, "  %-22s %7s %8s %11s %14s %9s", "damage", "tried", "refused",
                "loaded same", "loaded OTHER", "other exc"));
        for (Map.Entry<String, Tally> e : tallies.entrySet()) {
            Tally t = e.getValue();
            out.accept(String.format(Locale.ROOT, "  %-22s %7d %8d %11d %14d %9d", e.getKey(), t.tried, t.refused,
                    t.loadedSame, t.loadedDifferent, t.otherException));
        }
        for (Map.Entry<String, Tally> e : tallies.entrySet()) {
            out.accept("  " + e.getKey() + " refused by reason: " + e.getValue().reasons);
            for (String x : e.getValue().examples) {
                out.accept("  FINDING " + e.getKey() + ": " + x);
            }
        }
    }
}
