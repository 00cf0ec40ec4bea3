package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.cnl.experiment.CsvTable;
import io.github.cnl.experiment.PngAssert;
import io.github.cnl.experiment.SyntheticEpisodes;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PaperFiguresTest {

    @TempDir
    Path dir;

    private static List<String> names(List<Path> files) {
        return files.stream().map(p -> p.getFileName().toString()).toList();
    }

    @Test
    void writeAll_fullGrid_writesTheFiveFigures() throws IOException {
        SyntheticEpisodes.write(dir.resolve("episodes.csv"), SyntheticEpisodes.paperJoints(),
                new double[] {0.01, 0.03}, SyntheticEpisodes.paperNeighborhoods(), 2, false);
        Path out = dir.resolve("figures");

        List<Path> written = PaperFigures.writeAll(dir, out);

        assertEquals(List.of("fig5-error-vs-joints.png", "fig6-error-vs-neighborhood-2-3-6.png",
                "fig7-error-vs-neighborhood-10-20-30.png", "fig8-error-vs-endogenous-2-3-6.png",
                "fig9-error-vs-endogenous-10-20-30.png"), names(written));
        for (Path png : written) {
            PngAssert.assertPicture(png, SweepFigure.DEFAULT_WIDTH, SweepFigure.DEFAULT_HEIGHT, 20);
        }
        try (Stream<Path> files = Files.list(out)) {
            assertEquals(5, files.count(), "no temporary file left behind");
        }
    }

    @Test
    void writeAll_oneArmSize_skipsFigureFiveAndTitlesTheOthersWithThatArmOnly() throws IOException {
        SyntheticEpisodes.write(dir.resolve("episodes.csv"), new int[] {3}, new double[] {0.03}, new int[] {0, 8}, 2,
                false);
        List<Path> written = PaperFigures.writeAll(dir, dir.resolve("out"));
        assertEquals(List.of("fig6-error-vs-neighborhood-3.png", "fig8-error-vs-endogenous-3.png"),
                names(written), "Fig. 5 of one arm size would be a single point");
        for (PaperFigures.Spec spec : PaperFigures.specs(CsvTable.read(dir.resolve("episodes.csv")))) {
            if (spec.fileName().startsWith("fig6")) {
                assertEquals("Goal error against neighbourhood size, 3 joints", spec.figure()
                        .chart(CsvTable.read(dir.resolve("episodes.csv"))).orElseThrow().getTitle().getText());
            }
        }
    }

    @Test
    void writeAll_columnsInAnotherOrder_sameFigures() throws IOException {
        SyntheticEpisodes.write(dir.resolve("episodes.csv"), new int[] {2, 10}, new double[] {0.03},
                new int[] {0, 4}, 2, true);
        assertEquals(5, PaperFigures.writeAll(dir, dir.resolve("out")).size());
    }

    @Test
    void writeAll_cellsOfSomeFiguresMissing_skipsThoseFigures() throws IOException {
        SyntheticEpisodes.write(dir.resolve("episodes.csv"), new int[] {2, 3}, new double[] {0.03},
                new int[] {0, 4}, 2, false);
        List<Path> written = PaperFigures.writeAll(dir, dir.resolve("out"));
        assertEquals(List.of("fig5-error-vs-joints.png", "fig6-error-vs-neighborhood-2-3.png",
                "fig8-error-vs-endogenous-2-3.png"), names(written));
        try (Stream<Path> files = Files.list(dir.resolve("out"))) {
            assertTrue(files.noneMatch(f -> f.getFileName().toString().startsWith("fig7")), "no arm of more than 6 joints");
        }
    }

    @Test
    void writeAll_otherArmSizes_namesEachFigureByTheArmsItDraws() throws IOException {
        SyntheticEpisodes.write(dir.resolve("episodes.csv"), new int[] {4, 6, 10}, new double[] {0.03},
                new int[] {0, 8}, 2, false);
        assertEquals(List.of("fig5-error-vs-joints.png", "fig6-error-vs-neighborhood-4-6.png", "fig7-error-vs-neighborhood-10.png",
                "fig8-error-vs-endogenous-4-6.png", "fig9-error-vs-endogenous-10.png"),
                names(PaperFigures.writeAll(dir, dir.resolve("out"))));
    }

    @Test
    void writeAll_noKnZeroAndNoThreePercent_writesNothing() throws IOException {
        SyntheticEpisodes.write(dir.resolve("episodes.csv"), new int[] {2}, new double[] {0.02},
                new int[] {4}, 1, false);
        assertEquals(List.of(), PaperFigures.writeAll(dir, dir.resolve("out")));
    }

    @Test
    void writeAll_headerOnly_writesNothing() throws IOException {
        Files.writeString(dir.resolve("episodes.csv"), String.join(",", SyntheticEpisodes.HEADER) + "\n");
        assertEquals(List.of(), PaperFigures.writeAll(dir, dir.resolve("out")));
    }

    @Test
    void writeAll_missingEpisodesFile_saysWhich() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> PaperFigures.writeAll(dir.resolve("nowhere"), dir.resolve("out")));
        assertTrue(e.getMessage().contains("episodes.csv"), e.getMessage());
    }

    @Test
    void writeAll_malformedRow_namesTheLine() throws IOException {
        SyntheticEpisodes.write(dir.resolve("episodes.csv"), new int[] {2}, new double[] {0.03}, new int[] {0}, 2, false);
        Files.writeString(dir.resolve("episodes.csv"), "2,50.0,0.03\n", java.nio.file.StandardOpenOption.APPEND);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> PaperFigures.writeAll(dir, dir.resolve("out")));
        assertEquals("episodes.csv line 4: expected 26 fields as in the header, got 3", e.getMessage());
    }

    @Test
    void writeAll_textWhereANumberBelongs_namesLineAndColumn() throws IOException {
        SyntheticEpisodes.writeRows(dir.resolve("episodes.csv"), SyntheticEpisodes.HEADER, List.of(List.of(
                "2", "50.0", "0.03", "0", "1.0", "0.1", "1000", "200", "area", "0", "1", "oops", "0", "0", "1", "0",
                "0", "0", "0", "0", "0", "0", "0", "0", "0", "0")), false);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> PaperFigures.writeAll(dir, dir.resolve("out")));
        assertEquals("episodes.csv line 2, column mean_error: expected a number, got 'oops'", e.getMessage());
    }

    @Test
    void writeAll_lackingAColumn_namesIt() throws IOException {
        Files.writeString(dir.resolve("episodes.csv"), "joints,precision,neighborhood,mean_error\n2,0.03,0,0.1\n");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> PaperFigures.writeAll(dir, dir.resolve("out")));
        assertTrue(e.getMessage().contains("mean_neighborhood"), e.getMessage());
    }
}
