// Defines the element, nothing more: the page as a page author might first write it.
import { defineGhostlightGame } from '../../../src/embed/index';

defineGhostlightGame();
