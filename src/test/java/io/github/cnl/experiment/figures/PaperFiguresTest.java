package io.github.cnl.experiment.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PaperFiguresTest {

    @TempDir
    Path dir;

    @Test
    void writeAll_fullGrid_writesTheFiveFigures() throws IOException {
        SyntheticEpisodes.write(dir.resolve("episodes.csv"), SyntheticEpisodes.paperJoints(),
                new double[] {0.01, 0.03}, SyntheticEpisodes.paperNeighborhoods(), 2, false);
        Path out = dir.resolve("figures");

        List<Path> written = PaperFigures.writeAll(dir, out);

        assertEquals(List.of("fig5-error-vs-joints.png", "fig6-error-vs-neighborhood-2-3-6.png",
                "fig7-error-vs-neighborhood-10-20-30.png", "fig8-error-vs-endogenous-2-3-6.png",
                "fig9-error-vs-endogenous-10-20-30.png"),
                written.stream().map(p -> p.getFileName().toString()).toList());
        for (Path png : written) {
            PngAssert.assertPicture(png, SweepFigure.DEFAULT_WIDTH, SweepFigure.DEFAULT_HEIGHT, 20);
        }
    }
}
