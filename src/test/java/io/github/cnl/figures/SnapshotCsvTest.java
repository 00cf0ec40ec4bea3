package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.core.ContextSnapshot;
import io.github.cnl.core.LearnerSnapshot;
import io.github.cnl.core.LearnerStatistics;
import io.github.cnl.studies.ArmPictures;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class SnapshotCsvTest {

    @TempDir
    Path dir;

    private static final LearnerStatistics NO_STATS = new LearnerStatistics(0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0);

    private static LearnerSnapshot awkward() {
        return new LearnerSnapshot(List.of(
                new ContextSnapshot(3, new double[] {0.1, -0.0}, new double[] {0.30000000000000004, Double.MIN_VALUE},
                        -2, new double[] {1e308, -1.0 / 3, Math.PI}),
                new ContextSnapshot(9, new double[] {-50, 1e-300}, new double[] {50, 2}, 41,
                        new double[] {0, 0.1 + 0.2, -7.25})),
                NO_STATS);
    }

    @Test
    void write_headerNamesRangesThenCoefficients() throws IOException {
        Path csv = SnapshotCsv.write(awkward(), dir.resolve("s/contexts.csv"));
        List<String> lines = Files.readAllLines(csv);
        assertEquals("id,confidence,start_0,end_0,start_1,end_1,a_0,a_1,a_2", lines.get(0));
        assertEquals("3,-2,0.1,0.30000000000000004,-0.0,4.9E-324,1.0E308,-0.3333333333333333,3.141592653589793",
                lines.get(1));
        assertEquals(3, lines.size());
        try (Stream<Path> files = Files.list(csv.getParent())) {
            assertEquals(1, files.count(), "no temporary file left behind");
        }
    }

    @Test
    void write_withNames_headerNamesEachPerceptionWithItsUnit_andReadsBackTheSame() throws IOException {
        Path csv = SnapshotCsv.write(awkward(), dir.resolve("named.csv"), List.of("x_lu", "theta1_crad"));
        assertEquals("id,confidence,start_x_lu,end_x_lu,start_theta1_crad,end_theta1_crad,a_0,a_x_lu,a_theta1_crad",
                Files.readAllLines(csv).get(0));
        assertEquals(awkward().contexts(), SnapshotCsv.read(csv));
        assertThrows(IllegalArgumentException.class, () -> SnapshotCsv.header(List.of("x", "x")));
        assertThrows(IllegalArgumentException.class, () -> SnapshotCsv.header(List.of("1")));
    }

    @Test
    void armPicture_namesThePlanarArmsPerceptionsWithUnits() {
        assertEquals(List.of("x_lu", "y_lu", "theta1_crad", "theta2_crad"), ArmPictures.perceptionNames(3));
    }

    @Test
    void read_afterWrite_exactlyTheSameContexts() throws IOException {
        Path csv = SnapshotCsv.write(awkward(), dir.resolve("contexts.csv"));
        assertEquals(awkward().contexts(), SnapshotCsv.read(csv));
    }

    @Test
    void read_columnsInAnyOrder() throws IOException {
        Path csv = dir.resolve("shuffled.csv");
        Files.writeString(csv, "a_1,end_0,id,a_0,start_0,confidence\n2.5,4.0,7,-1.0,1.0,3\n");
        ContextSnapshot c = SnapshotCsv.read(csv).get(0);
        assertEquals(new ContextSnapshot(7, new double[] {1}, new double[] {4}, 3, new double[] {-1, 2.5}), c);
    }

    @Test
    void write_noContexts_headerAloneAndReadsBackEmpty() throws IOException {
        Path csv = SnapshotCsv.write(new LearnerSnapshot(List.of(), NO_STATS), dir.resolve("none.csv"));
        assertEquals(List.of("id,confidence"), Files.readAllLines(csv));
        assertEquals(List.of(), SnapshotCsv.read(csv));
    }

    @Test
    void write_mixedDimensions_rejected() {
        LearnerSnapshot mixed = new LearnerSnapshot(List.of(
                new ContextSnapshot(0, new double[] {0}, new double[] {1}, 0, new double[] {0, 0}),
                new ContextSnapshot(1, new double[] {0, 0}, new double[] {1, 1}, 0, new double[] {0, 0, 0})), NO_STATS);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> SnapshotCsv.write(mixed, dir.resolve("m.csv")));
        assertTrue(e.getMessage().contains("context 1 has 2"), e.getMessage());
    }

    @Test
    void read_malformed_clearErrors() throws IOException {
        Path csv = dir.resolve("bad.csv");
        Files.writeString(csv, "id,confidence,start_0,end_0,a_0\n1,2,0.5,1.0\n");
        assertEquals("bad.csv line 2: expected 5 fields as in the header, got 4",
                assertThrows(IllegalArgumentException.class, () -> SnapshotCsv.read(csv)).getMessage());
        Files.writeString(csv, "id,confidence,start_0,end_0,a_0,a_1\n1,2.5,0.5,1.0,0,0\n");
        assertEquals("bad.csv line 2, column confidence: expected an integer, got '2.5'",
                assertThrows(IllegalArgumentException.class, () -> SnapshotCsv.read(csv)).getMessage());
        Files.writeString(csv, "id,confidence,start_0,end_0,a_0\n1,2,0.5,1.0,0\n");
        assertTrue(assertThrows(IllegalArgumentException.class, () -> SnapshotCsv.read(csv)).getMessage()
                .contains("lacks column(s) [a_1]"));
        assertTrue(assertThrows(IllegalArgumentException.class, () -> SnapshotCsv.read(dir.resolve("no.csv")))
                .getMessage().contains("does not exist"));
    }

    @Test
    void header_negativeDimension_rejected() {
        assertEquals("dimension must be >= 0, got -1",
                assertThrows(IllegalArgumentException.class, () -> SnapshotCsv.header(-1)).getMessage());
    }

    @Property(tries = 100, seed = "20240601")
    void roundTrip_anyDoubles_bitIdentical(@ForAll double s0, @ForAll double e0, @ForAll double a0, @ForAll double a1,
            @ForAll int confidence, @ForAll long id) throws IOException {
        Path folder = Files.createTempDirectory("snapshot-csv");
        try {
            LearnerSnapshot snapshot = new LearnerSnapshot(List.of(new ContextSnapshot(id, new double[] {s0},
                    new double[] {e0}, confidence, new double[] {a0, a1})), NO_STATS);
            Path csv = SnapshotCsv.write(snapshot, folder.resolve("c.csv"));
            assertEquals(snapshot.contexts(), SnapshotCsv.read(csv));
        } finally {
            try (Stream<Path> files = Files.list(folder)) {
                for (Path f : files.toList()) {
                    Files.delete(f);
                }
            }
            Files.delete(folder);
        }
    }
}
