package io.github.cnl.bench;

import io.github.cnl.core.ContextLearner;
import io.github.cnl.core.LearnerState;
import io.github.cnl.persist.LearnerFile;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.function.Consumer;

/**
 * Section 1 of the {@link TrustCensus}: every kind of bad call of the {@link BadInputCatalogue} on a
 * learner that has learnt 200 situations. A kind passes when the call throws the expected kind of
 * exception, its message names the argument, the learners' saved states are byte-identical before
 * and after (or, for a call whose legitimate part commits, identical to a copy that ran only that
 * part), and the learner still learns and saves afterwards.
 */
final class BadInputCensus {

    /** What a kind of bad call did. */
    record Outcome(BadInputCatalogue.Case kind, boolean refused, boolean clear, boolean unchanged, boolean stillWorks,
            String detail) {

        boolean passed() {
            return refused && clear && unchanged && stillWorks;
        }
    }

    /** The census: every outcome. */
    record Report(List<Outcome> outcomes) {

        long count(java.util.function.Predicate<Outcome> p) {
            return outcomes.stream().filter(p).count();
        }

        List<Outcome> failures() {
            return outcomes.stream().filter(o -> !o.passed()).toList();
        }
    }

    private final Path dir;

    /** @param dir a scratch directory */
    BadInputCensus(Path dir) {
        this.dir = dir;
    }

    /** Runs every kind of the catalogue. */
    Report run(long seed) throws IOException {
        BadInputCatalogue.Fixture fixture = BadInputCatalogue.Fixture.create(dir, seed);
        List<Outcome> outcomes = new ArrayList<>();
        for (BadInputCatalogue.Case kind : BadInputCatalogue.cases()) {
            outcomes.add(check(fixture, kind));
        }
        return new Report(outcomes);
    }

    private Outcome check(BadInputCatalogue.Fixture f, BadInputCatalogue.Case kind) throws IOException {
        byte[] trainedBefore = bytes(f.trained().exportState());
        byte[] multiBefore = bytes(f.multi().exportState());
        byte[] emptyBefore = bytes(f.empty().exportState());
        byte[] expected = trainedBefore;
        if (kind.legitimate() != null) {
            ContextLearner copy = ContextLearner.fromState(f.trained().exportState());
            kind.legitimate().accept(copy);
            expected = bytes(copy.exportState());
        }
        Throwable thrown = null;
        try {
            kind.call().run(f);
        } catch (Throwable t) {
            thrown = t;
        }
        boolean refused = thrown != null && kind.expected().isInstance(thrown);
        String message = thrown == null ? "" : String.valueOf(thrown.getMessage());
        boolean clear = refused && message.toLowerCase(Locale.ROOT).contains(kind.names().toLowerCase(Locale.ROOT))
                && message.lines().count() == 1;
        boolean unchanged = Arrays.equals(expected, bytes(f.trained().exportState()))
                && Arrays.equals(multiBefore, bytes(f.multi().exportState()))
                && Arrays.equals(emptyBefore, bytes(f.empty().exportState()));
        boolean stillWorks = stillWorks(f);
        String detail = thrown == null ? "accepted (no exception)"
                : thrown.getClass().getSimpleName() + ": " + firstLine(message);
        if (!Files.notExists(f.outDir())) {
            detail += "; created " + f.outDir().getFileName();
            unchanged = false;
            deleteTree(f.outDir());
        }
        return new Outcome(kind, refused, clear, unchanged, stillWorks, detail);
    }

    /** One more situation learnt and the learner saved and loaded back to the same state. */
    private boolean stillWorks(BadInputCatalogue.Fixture f) {
        try {
            f.learnOne();
            Path file = dir.resolve("after.json");
            LearnerFile.save(f.trained(), file);
            return Arrays.equals(bytes(f.trained().exportState()), bytes(LearnerFile.load(file).exportState()));
        } catch (RuntimeException | IOException e) {
            return false;
        }
    }

    private byte[] bytes(LearnerState state) throws IOException {
        Path file = dir.resolve("state.json");
        LearnerFile.write(state, file);
        return Files.readAllBytes(file);
    }

    private static String firstLine(String message) {
        int nl = message.indexOf('\n');
        return nl < 0 ? message : message.substring(0, nl) + " ...";
    }

    static void deleteTree(Path root) throws IOException {
        if (!Files.exists(root)) {
            return;
        }
        try (var walk = Files.walk(root)) {
            for (Path p : walk.sorted(java.util.Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }

    /** Prints every kind with what it threw. */
    static void list(Report r, Consumer<String> out) {
        for (Outcome o : r.outcomes()) {
            out.accept("  " + (o.passed() ? "ok   " : "FAIL ") + o.kind().group() + " / " + o.kind().name() + ": "
                    + o.detail());
        }
    }

    /** Prints the section's table and every failure. */
    static void print(Report r, Consumer<String> out) {
        out.accept(String.format(Locale.ROOT, "  kinds tried                         %5d", r.outcomes().size()));
        out.accept(String.format(Locale.ROOT, "  refused (expected exception)        %5d", r.count(Outcome::refused)));
        out.accept(String.format(Locale.ROOT, "  ... with a message naming the arg   %5d", r.count(Outcome::clear)));
        out.accept(String.format(Locale.ROOT, "  state unchanged                     %5d", r.count(Outcome::unchanged)));
        out.accept(String.format(Locale.ROOT, "  still learns and saves afterwards   %5d", r.count(Outcome::stillWorks)));
        out.accept(String.format(Locale.ROOT, "  all four                            %5d", r.count(Outcome::passed)));
        List<String> groups = r.outcomes().stream().map(o -> o.kind().group()).distinct().toList();
        StringBuilder by = new StringBuilder("  by group:");
        for (String g : groups) {
            long all = r.count(o -> o.kind().group().equals(g));
            long ok = r.count(o -> o.kind().group().equals(g) && o.passed());
            by.append(' ').append(g).append(' ').append(ok).append('/').append(all);
        }
        out.accept(by.toString());
        for (Outcome o : r.failures()) {
            out.accept("  FINDING " + o.kind().group() + " / " + o.kind().name() + ": "
                    + (o.refused() ? "" : "not refused as " + o.kind().expected().getSimpleName() + "; ")
                    + (o.refused() && !o.clear() ? "message does not name '" + o.kind().names() + "'; " : "")
                    + (o.unchanged() ? "" : "STATE CHANGED; ") + (o.stillWorks() ? "" : "learner broken afterwards; ")
                    + o.detail());
        }
    }
}
