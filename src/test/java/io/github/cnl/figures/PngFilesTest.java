package io.github.cnl.figures;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;

import io.github.cnl.experiment.PngAssert;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.stream.Stream;
import org.jfree.chart.ChartFactory;
import org.jfree.chart.JFreeChart;
import org.jfree.data.xy.XYSeries;
import org.jfree.data.xy.XYSeriesCollection;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

class PngFilesTest {

    @TempDir
    Path dir;

    private static JFreeChart chart() {
        XYSeries s = new XYSeries("s");
        s.add(0, 0);
        s.add(1, 1);
        return ChartFactory.createXYLineChart("t", "x", "y", new XYSeriesCollection(s));
    }

    @Test
    void save_replacesAnExistingFile_andLeavesNoTemporaryFile() throws IOException {
        Path png = dir.resolve("deep/er/chart.png");
        Files.createDirectories(png.getParent());
        Files.writeString(png, "not a picture");
        PngFiles.save(chart(), 320, 240, png);
        PngAssert.assertPicture(png, 320, 240, 5);
        try (Stream<Path> files = Files.list(png.getParent())) {
            assertEquals(List.of(png), files.toList());
        }
    }

    @Test
    void save_sizeOutOfRange_rejected() {
        assertEquals("height must be in [100, 10000] pixels, got 20000", assertThrows(IllegalArgumentException.class,
                () -> PngFiles.save(chart(), 200, 20_000, dir.resolve("c.png"))).getMessage());
    }
}
