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

class EpisodesCsvTest {

    @TempDir
    Path dir;

    @Test
    void read_absentFile_isEmpty() throws IOException {
        EpisodesCsv.Contents c = EpisodesCsv.read(dir.resolve("episodes.csv"));
        assertEquals(List.of(), c.rows());
        assertEquals(0, c.completeLength());
    }

    @Test
    void read_trailingHalfLine_isIgnored() throws IOException {
        Path file = dir.resolve("episodes.csv");
        String complete = EpisodeRow.HEADER + "\n" + Rows.row(1, 0.02).toCsvLine() + "\n"
                + Rows.row(0, 0.03).toCsvLine() + "\n";
        String half = Rows.row(2, 0.04).toCsvLine().substring(0, 30);
        Files.writeString(file, complete + half);
        EpisodesCsv.Contents c = EpisodesCsv.read(file);
        assertEquals(List.of(Rows.row(0, 0.03), Rows.row(1, 0.02)), c.rows());
        assertEquals(complete.length(), c.completeLength());
        assertTrue(c.partialTail());
    }

    @Test
    void read_halfHeader_isEmpty() throws IOException {
        Path file = dir.resolve("episodes.csv");
        Files.writeString(file, EpisodeRow.HEADER.substring(0, 20));
        EpisodesCsv.Contents c = EpisodesCsv.read(file);
        assertEquals(0, c.completeLength());
        assertTrue(c.partialTail());
    }

    @Test
    void read_otherHeader_throws() throws IOException {
        Path file = dir.resolve("episodes.csv");
        Files.writeString(file, "a,b\n1,2\n");
        assertThrows(IllegalArgumentException.class, () -> EpisodesCsv.read(file));
    }

    @Test
    void read_malformedCompleteLine_throwsWithLineNumber() throws IOException {
        Path file = dir.resolve("episodes.csv");
        Files.writeString(file, EpisodeRow.HEADER + "\n" + Rows.row(0, 0.02).toCsvLine() + "\nbroken\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> EpisodesCsv.read(file));
        assertTrue(e.getMessage().contains("line 3"), e.getMessage());
    }

    @Test
    void appender_cutsThePartialLineAndAppendsWholeLines() throws IOException {
        Path file = dir.resolve("episodes.csv");
        Files.writeString(file, EpisodeRow.HEADER + "\n" + Rows.row(0, 0.02).toCsvLine() + "\n2,50.0,0.0");
        EpisodesCsv.Contents c = EpisodesCsv.read(file);
        try (EpisodesCsv.Appender appender = EpisodesCsv.openAppender(file, c)) {
            appender.append(Rows.row(1, 0.05));
        }
        assertEquals(List.of(EpisodeRow.HEADER, Rows.row(0, 0.02).toCsvLine(), Rows.row(1, 0.05).toCsvLine()),
                Files.readAllLines(file));
    }

    @Test
    void appender_newFile_startsWithHeader() throws IOException {
        Path file = dir.resolve("episodes.csv");
        try (EpisodesCsv.Appender appender = EpisodesCsv.openAppender(file, EpisodesCsv.Contents.EMPTY)) {
            appender.append(Rows.row(0, 0.05));
        }
        assertEquals(List.of(Rows.row(0, 0.05)), EpisodesCsv.read(file).rows());
        assertFalse(EpisodesCsv.read(file).partialTail());
    }

    @Test
    void finalise_sortsAndLeavesNoTemporaryFile() throws IOException {
        Path file = dir.resolve("episodes.csv");
        Files.writeString(file, "old content");
        GridCell bigger = new GridCell(10, 50, 0.03, 0, 1, 0.1, 50, 20, Rows.CELL.goals());
        EpisodesCsv.finalise(file, List.of(Rows.row(bigger, 0, 0.1), Rows.row(1, 0.2), Rows.row(0, 0.3)));
        assertEquals(List.of(EpisodeRow.HEADER, Rows.row(0, 0.3).toCsvLine(), Rows.row(1, 0.2).toCsvLine(),
                Rows.row(bigger, 0, 0.1).toCsvLine()), Files.readAllLines(file));
        try (var files = Files.list(dir)) {
            assertEquals(List.of(file), files.toList());
        }
    }

    @Test
    void finalise_duplicateKey_throws() {
        Path file = dir.resolve("episodes.csv");
        assertThrows(IllegalArgumentException.class,
                () -> EpisodesCsv.finalise(file, List.of(Rows.row(0, 0.1), Rows.row(0, 0.2))));
    }
}
