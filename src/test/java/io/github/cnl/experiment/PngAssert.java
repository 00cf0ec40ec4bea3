package io.github.cnl.experiment;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.HashSet;
import java.util.Set;
import javax.imageio.ImageIO;

/** Checks that a PNG file is a real, non-blank picture of the expected size. */
public final class PngAssert {

    private PngAssert() {
    }

    /**
     * @param png the file
     * @param width expected width
     * @param height expected height
     * @param minColours fewest distinct colours expected
     * @return the decoded image
     */
    public static BufferedImage assertPicture(Path png, int width, int height, int minColours) throws IOException {
        assertTrue(Files.isRegularFile(png), png + " exists");
        BufferedImage image = ImageIO.read(png.toFile());
        assertNotNull(image, png + " decodes as an image");
        assertEquals(width, image.getWidth(), "width");
        assertEquals(height, image.getHeight(), "height");
        Set<Integer> colours = new HashSet<>();
        long nonWhite = 0;
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                int rgb = image.getRGB(x, y) & 0xFFFFFF;
                colours.add(rgb);
                if (rgb != 0xFFFFFF) {
                    nonWhite++;
                }
            }
        }
        assertTrue(colours.size() >= minColours, "at least " + minColours + " colours, got " + colours.size());
        assertTrue(nonWhite > (long) width * height / 100, "more than 1 % non-white pixels, got " + nonWhite);
        assertEquals(0xFFFFFF, image.getRGB(1, 1) & 0xFFFFFF, "white background in the corner");
        return image;
    }

    /** @return how many pixels of the image have exactly this colour */
    public static long count(BufferedImage image, int rgb) {
        long n = 0;
        for (int y = 0; y < image.getHeight(); y++) {
            for (int x = 0; x < image.getWidth(); x++) {
                if ((image.getRGB(x, y) & 0xFFFFFF) == rgb) {
                    n++;
                }
            }
        }
        return n;
    }
}
