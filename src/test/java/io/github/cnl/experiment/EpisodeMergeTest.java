package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class EpisodeMergeTest {

    @TempDir
    Path dir;

    private Path write(String name, EpisodeRow... rows) throws IOException {
        Path d = dir.resolve(name);
        Files.createDirectories(d);
        EpisodesCsv.finalise(d.resolve(EpisodesCsv.FILE_NAME), List.of(rows));
        return d;
    }

    @Test
    void merge_identicalRows_keptOnce() throws IOException {
        EpisodeRow a = Rows.row(0, 0.02);
        EpisodeRow slowerA = new EpisodeRow(a.cell(), 0, a.seed(), a.meanError(), a.medianError(), a.stdError(),
                a.contexts(), a.endogenousKept(), a.endogenousProposed(), a.meanNeighborhood(), a.created(),
                a.destroyed(), a.extensions(), a.good(), a.bad(), a.failedFits(), 7.5, 0.5);
        Path one = write("one", a, Rows.row(1, 0.03));
        Path two = write("two", slowerA, Rows.row(2, 0.04));
        EpisodeMerge.Outcome outcome = EpisodeMerge.prepare(dir.resolve("out"), List.of(one, two)).write();
        assertEquals(3, outcome.rows());
        assertEquals(1, outcome.duplicates());
        assertEquals(List.of(a, Rows.row(1, 0.03), Rows.row(2, 0.04)),
                EpisodesCsv.read(dir.resolve("out").resolve(EpisodesCsv.FILE_NAME)).rows());
        assertEquals(2, Files.readAllLines(dir.resolve("out").resolve(SummaryCsv.FILE_NAME)).size());
    }

    @Test
    void merge_conflictingRows_refusedNamingBothFilesAndWritingNothing() throws IOException {
        Path one = write("one", Rows.row(0, 0.02));
        Path two = write("two", Rows.row(0, 0.05));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> EpisodeMerge.prepare(dir.resolve("out"), List.of(one, two)));
        assertTrue(e.getMessage().startsWith("conflicting rows for "), e.getMessage());
        assertTrue(e.getMessage().contains("one") && e.getMessage().contains("two"), e.getMessage());
        assertTrue(e.getMessage().contains("mean_error 0.02 vs 0.05"), e.getMessage());
        assertFalse(Files.exists(dir.resolve("out")));
    }

    @Test
    void merge_acceptsFilesAndIncludesTheOutputsOwnRows() throws IOException {
        Path out = write("out", Rows.row(0, 0.02));
        Path two = write("two", Rows.row(1, 0.03));
        EpisodeMerge.Outcome outcome = EpisodeMerge.prepare(out, List.of(two.resolve(EpisodesCsv.FILE_NAME))).write();
        assertEquals(2, outcome.rows());
        assertEquals(2, outcome.inputs().size());
    }

    @Test
    void merge_missingInput_throws() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> EpisodeMerge.prepare(dir.resolve("out"), List.of(dir.resolve("nowhere"))));
        assertTrue(e.getMessage().contains("nowhere"), e.getMessage());
    }
}
