package io.github.cnl.figures;

import io.github.cnl.persist.AtomicFile;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Objects;
import org.jfree.chart.ChartUtils;
import org.jfree.chart.JFreeChart;

/** Writes a chart as a PNG file atomically: to a temporary file beside the target, then moved. */
final class PngFiles {

    /** Smallest accepted picture side, in pixels. */
    static final int MIN_SIDE = 100;
    /** Largest accepted picture side, in pixels. */
    static final int MAX_SIDE = 10_000;

    private PngFiles() {
    }

    /**
     * Asks AWT for headless mode unless the property was already set: figures never open a window.
     * Has an effect only before AWT starts.
     */
    static void headless() {
        if (System.getProperty("java.awt.headless") == null) {
            System.setProperty("java.awt.headless", "true");
        }
    }

    /**
     * @param width a picture width
     * @param height a picture height
     * @throws IllegalArgumentException if a side is outside [MIN_SIDE, MAX_SIDE]
     */
    static void checkSize(int width, int height) {
        if (width < MIN_SIDE || width > MAX_SIDE) {
            throw new IllegalArgumentException("width must be in [" + MIN_SIDE + ", " + MAX_SIDE + "] pixels, got " + width);
        }
        if (height < MIN_SIDE || height > MAX_SIDE) {
            throw new IllegalArgumentException("height must be in [" + MIN_SIDE + ", " + MAX_SIDE + "] pixels, got " + height);
        }
    }

    /**
     * Saves a chart; creates the parent folders; replaces an existing file.
     *
     * @param chart the chart
     * @param width picture width in pixels
     * @param height picture height in pixels
     * @param png the target file
     * @return {@code png}
     * @throws IOException if writing fails (no temporary file is left behind)
     */
    static Path save(JFreeChart chart, int width, int height, Path png) throws IOException {
        Objects.requireNonNull(chart, "chart");
        Objects.requireNonNull(png, "png");
        checkSize(width, height);
        Path target = png.toAbsolutePath();
        Path dir = target.getParent();
        Files.createDirectories(dir);
        AtomicFile.write(target, out -> ChartUtils.writeChartAsPNG(out, chart, width, height));
        return png;
    }
}
