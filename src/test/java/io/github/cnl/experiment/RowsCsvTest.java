package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class RowsCsvTest {

    private static final Plan PLAN = TinySweeps.plan(TinySweeps.grid(), 2, ShardSpec.WHOLE);
    private static final Schema SCHEMA = PLAN.schema();

    @TempDir
    Path dir;

    private static Row row(int index) {
        PlannedEpisode p = PLAN.allEpisodes().get(index);
        return TinySweeps.row(p.cell(), p.episode(), p.seed(), 0.01 * (index + 1));
    }

    private Path write(String text) throws IOException {
        Path file = dir.resolve("episodes.csv");
        Files.writeString(file, text, StandardCharsets.UTF_8);
        return file;
    }

    @Test
    void read_absentFile_isEmpty() throws IOException {
        assertEquals(RowsCsv.Contents.EMPTY, RowsCsv.read(dir.resolve("none.csv"), PLAN));
    }

    @Test
    void read_tornLastLine_isReportedWithItsNumberAndLeftOut() throws IOException {
        String whole = SCHEMA.headerLine() + "\n" + row(3).toCsvLine() + "\n" + row(0).toCsvLine() + "\n";
        Path file = write(whole + row(1).toCsvLine().substring(0, 20));
        RowsCsv.Contents c = RowsCsv.read(file, PLAN);
        assertEquals(List.of(row(0), row(3)), c.rows());
        assertEquals(4, c.tornLine());
        assertEquals(whole.getBytes(StandardCharsets.UTF_8).length, c.completeLength());
    }

    @Test
    void read_halfHeader_isEmptyAndTorn() throws IOException {
        RowsCsv.Contents c = RowsCsv.read(write(SCHEMA.headerLine().substring(0, 10)), PLAN);
        assertEquals(List.of(), c.rows());
        assertEquals(0, c.completeLength());
        assertEquals(1, c.tornLine());
    }

    @Test
    void read_keptRowWithAValueNoEpisodeGives_isRefusedWithItsLineNumber() throws IOException {
        String[] fields = row(0).toCsvLine().split(",", -1);
        String[][] edits = {{"mean_error", "NaN"}, {"mean_error", "-7.0"}, {"mean_error", "1.0E308"},
            {"mean_error", "1.5"}, {"std_error", "Infinity"}, {"contexts", "-7"}, {"learning_s", "1.0E308"},
            {"mean_neighborhood", "NaN"}};
        for (String[] edit : edits) {
            String[] edited = fields.clone();
            edited[SCHEMA.header().indexOf(edit[0])] = edit[1];
            Path file = write(SCHEMA.headerLine() + "\n" + String.join(",", edited) + "\n" + row(1).toCsvLine() + "\n");
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> RowsCsv.read(file, PLAN),
                    edit[0] + " " + edit[1]);
            assertTrue(e.getMessage().startsWith(file + " line 2 is damaged"), e.getMessage());
            assertTrue(e.getMessage().contains(edit[0] + " must be in [0, "), e.getMessage());
        }
    }

    @Test
    void read_tornRowInTheMiddle_isRefusedWithItsLineNumber() throws IOException {
        Path file = write(SCHEMA.headerLine() + "\n" + row(0).toCsvLine() + "\n" + row(1).toCsvLine().substring(0, 30)
                + "\n" + row(2).toCsvLine() + "\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> RowsCsv.read(file, PLAN));
        assertTrue(e.getMessage().contains("line 3 is damaged"), e.getMessage());
    }

    @Test
    void read_rowOfAnotherSeedPlan_isRefusedWithItsLineNumber() throws IOException {
        Row other = TinySweeps.row(row(1).cell(), row(1).episode(), row(1).seed() ^ 1, 0.5);
        Path file = write(SCHEMA.headerLine() + "\n" + row(0).toCsvLine() + "\n" + other.toCsvLine() + "\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> RowsCsv.read(file, PLAN));
        assertTrue(e.getMessage().contains("line 3") && e.getMessage().contains("is not the plan's"), e.getMessage());
    }

    @Test
    void read_otherHeader_throws() throws IOException {
        Path file = write("a,b\n");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> RowsCsv.read(file, PLAN)).getMessage()
                .contains("is not a sweep rows file"));
    }

    @Test
    void read_sameEpisodeTwice_keptOnceIfEqualRefusedIfNot() throws IOException {
        Path same = write(SCHEMA.headerLine() + "\n" + row(0).toCsvLine() + "\n" + row(0).toCsvLine() + "\n");
        assertEquals(1, RowsCsv.read(same, PLAN).rows().size());
        Row changed = TinySweeps.row(row(0).cell(), 0, row(0).seed(), 0.9);
        Path other = write(SCHEMA.headerLine() + "\n" + row(0).toCsvLine() + "\n" + changed.toCsvLine() + "\n");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> RowsCsv.read(other, PLAN)).getMessage()
                .contains("line 3 holds"));
    }

    @Test
    void appender_cutsTheTornLineAndAppendsWholeLines() throws IOException {
        Path file = write(SCHEMA.headerLine() + "\n" + row(0).toCsvLine() + "\n" + "2,50.0,0.0");
        try (RowsCsv.Appender a = RowsCsv.openAppender(file, SCHEMA, RowsCsv.read(file, PLAN))) {
            a.append(row(1));
        }
        assertEquals(List.of(SCHEMA.headerLine(), row(0).toCsvLine(), row(1).toCsvLine()), Files.readAllLines(file));
    }

    @Test
    void appender_newFile_startsWithHeader() throws IOException {
        Path file = dir.resolve("new.csv");
        try (RowsCsv.Appender a = RowsCsv.openAppender(file, SCHEMA, RowsCsv.Contents.EMPTY)) {
            a.append(row(2));
        }
        assertEquals(List.of(SCHEMA.headerLine(), row(2).toCsvLine()), Files.readAllLines(file));
    }

    @Test
    void finalise_sortsAndLeavesNoTemporaryFile() throws IOException {
        Path file = dir.resolve("episodes.csv");
        RowsCsv.finalise(file, SCHEMA, List.of(row(5), row(1), row(3)));
        assertEquals(List.of(SCHEMA.headerLine(), row(1).toCsvLine(), row(3).toCsvLine(), row(5).toCsvLine()),
                Files.readAllLines(file));
        try (var files = Files.list(dir)) {
            assertEquals(List.of(file), files.toList());
        }
        assertThrows(IllegalArgumentException.class, () -> RowsCsv.finalise(file, SCHEMA, List.of(row(1), row(1))));
    }
}
