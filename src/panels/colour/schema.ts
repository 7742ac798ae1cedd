import type { Schema } from '../../params/schema.ts';

export const schema = [
  { name: 'rgb', label: 'Colour (r, g, b)', type: 'colour', default: [0.9, 0.55, 0.15], help: 'a point of the RGB cube; CMY, HSV and YIQ are computed from it' },
  { name: 'monitor_gamma', label: 'Monitor γ (monitor_gamma)', type: 'number', min: 1, max: 3, default: 2.2, step: 0.05, help: 'the monitor’s exponent of slide 27; named monitor_gamma because gamma is the lab’s own display-correction switch' },
  { name: 'a', label: 'Framebuffer value a', type: 'number', min: 0, max: 1, default: 0.5, step: 0.01, help: 'the value the monitor is sent: it shows a^γ · maxIntensity' },
  { name: 'peak', label: 'Spectrum: peak', type: 'number', unit: 'nm', min: 420, max: 680, default: 590, step: 1, help: 'the bump of the smooth reflectance spectrum' },
  { name: 'width', label: 'Spectrum: width', type: 'number', unit: 'nm', min: 10, max: 100, default: 40, step: 1, help: 'the bump’s standard deviation' },
] as const satisfies Schema;
